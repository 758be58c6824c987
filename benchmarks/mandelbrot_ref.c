/* Plain C escape-time loop for the Mandelbrot set: the reference that course.fractals.mandelbrot
 * is timed against (benchmarks/cases_fractals.py) and compared with (tests/test_fractals_oracle.py:
 * equal counts on 99.9 % of a shallow view's pixels; deep in a zoom, where the two roundings of a
 * chaotic orbit can end at different counts, a 50-digit oracle judges both).
 *
 * Build: gcc -O2 -ffp-contract=off -shared -fPIC mandelbrot_ref.c -o libmandelbrot_ref.so
 * (-ffp-contract=off keeps gcc from fusing a*b+c into one rounding on machines with FMA, so
 * that the C loop rounds every product and every sum on its own: the exact-rounding route.)
 *
 * Pixel (row i, column j) is c = cx[j] + i cy[i]; the coordinate arrays are passed in, so that
 * both sides iterate exactly the same c. The count is the number of iterations z -> z*z + c
 * from z = 0 done before |z|^2 > 4, or max_iter if that never happens within max_iter
 * iterations. The arithmetic order (x2 = x*x, y2 = y*y, test x2 + y2 > 4, y = 2*x*y + cy,
 * x = x2 - y2 + cx) rounds every product and sum on its own; the NumPy code's complex arithmetic
 * may fuse x*x - y*y into one rounding.
 */
#include <stdint.h>

void mandelbrot_counts(const double *cx, int width, const double *cy, int height,
                       int max_iter, int32_t *counts)
{
    for (int i = 0; i < height; i++) {
        for (int j = 0; j < width; j++) {
            double x = 0.0, y = 0.0;
            int n = 0;
            while (n < max_iter) {
                double x2 = x * x, y2 = y * y;
                if (x2 + y2 > 4.0)
                    break;
                y = 2.0 * x * y + cy[i];
                x = x2 - y2 + cx[j];
                n++;
            }
            counts[(int64_t)i * width + j] = n;
        }
    }
}

/* The same loop for the Julia set of z -> z*z + c: pixel (i, j) is the starting point
 * z = zx[j] + i zy[i]; c = cx + i*cy is fixed. The test |z|^2 > 4 comes before the first
 * iteration, so a starting point outside the radius-2 circle counts 0. */
void julia_counts(const double *zx, int width, const double *zy, int height,
                  double cx, double cy, int max_iter, int32_t *counts)
{
    for (int i = 0; i < height; i++) {
        for (int j = 0; j < width; j++) {
            double x = zx[j], y = zy[i];
            int n = 0;
            while (n < max_iter) {
                double x2 = x * x, y2 = y * y;
                if (x2 + y2 > 4.0)
                    break;
                y = 2.0 * x * y + cy;
                x = x2 - y2 + cx;
                n++;
            }
            counts[(int64_t)i * width + j] = n;
        }
    }
}
