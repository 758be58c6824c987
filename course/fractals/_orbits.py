"""The escape-time engine: many orbits of z -> z**2 + c at once (section 7.6.1).

:func:`course.fractals.mandelbrot` and :func:`course.fractals.julia` hand their pixel grid
to :func:`escape_counts`, which returns for every pixel the first n with |z_n| > R (else
``max_iter``), or the smooth count from that z_n. NumPy pays a fixed cost for every array
operation, and a deep zoom's orbits escape late and at very different times, so the engine
is organised to spend its operations on orbits that are still alive:

Batches of steps between two escape tests
    Testing |z_n| > R after every step costs as much as the step itself. Instead the live
    orbits take ``BATCH`` steps with no test, and only the z that ends the batch is tested.
    That is exact because an orbit that has left the disc never comes back: if
    |z_n| > R >= 2 and |c| <= R, then

    .. math:: |z_{n+1}| \\ge |z_n|^2 - |c| > R^2 - R \\ge R,

    and a Mandelbrot parameter with |c| > R is out at z_1 = c already (it is tested there).
    So an orbit still inside at the end of a batch was inside at every step of it. For
    R >= 4 the margin, |z_{n+1}| > R(R - 1) >= 3R, is far beyond any rounding; at R = 2 it
    is not, and orbits that end a batch within 1e-4 of the edge are replayed at once.
    (A Julia set with |c| > R, where an orbit can come back, is tested every step.)

Replaying the orbits that left
    During a batch z is saved every ``SPACING`` steps (the checkpoints). An orbit outside at
    the end (or overflowed to inf or NaN, which compares as outside) has its checkpoints
    and c copied out and is retired; once ``REPLAY_AT`` of them have gathered, they are
    replayed together: the last checkpoint still inside says in which stretch of
    ``SPACING`` steps the orbit left, that stretch is stepped again with the very same array
    operations (so the very same roundings), and the first step past R gives the count and
    the z_n of the smooth value. The result is that of testing after every step.

A fixed set of live orbits
    New orbits first take single steps, each tested, for as long as more than one in
    ``_FIRST_STEPS_UNTIL`` of them leaves at a step (the outer parts of a wide view, where
    most orbits leave within a few steps); the others join the live set.
    ``CAPACITY`` orbits are iterated together, in stretches of ``_TILE`` whose arrays fit in
    the processor's cache. A retired orbit is parked at z = c = 0, where it rests; when an
    eighth of the slots are parked, they are refilled with new pixels (each orbit remembers
    the step at which it entered, so orbits that entered at different times share the
    batches). Every array operation therefore works on thousands of orbits, also when most
    pixels of a deep zoom are done and a few still run. Large images are shared out between
    ``WORKERS`` threads (NumPy releases Python's interpreter lock inside its operations).

The C loop's roundings
    Real and imaginary parts are float arrays, stacked as the two rows of one array so that
    one call squares both and one adds both parts of c, and every operation is the C
    loop's (``benchmarks/mandelbrot_ref.c``): ``x*x``, ``y*y``, ``(x + x)*y``,
    ``x*x - y*y``, then ``+ cx``, ``+ cy``; the test is ``x*x + y*y > R**2``. So integer
    counts equal the C loop's pixel for pixel, and smooth counts equal, to the last digit,
    the formula evaluated on the C loop's orbit. (Complex arrays, ``z = z*z; z += c``, take
    half the time a step, but NumPy's complex square fuses the multiply and subtraction of
    ``x*x - y*y`` into one rounding on processors with FMA; deep in a zoom those last-digit
    differences grow along the chaotic orbits until 0.5 % of the samples of the explorer's
    view at zoom 1e5 change by more than a band. Not used, so that results do not depend on
    the processor.)

Shortcuts
    Pixels inside the main cardioid or the period-2 bulb are found by a closed formula and
    not iterated; when the whole window is far from both (measured against the cardioid's
    boundary), the formula is not even evaluated. An orbit that repeats a value *exactly*
    is periodic and will never escape: every ``PERIOD_EVERY`` batches z is compared with a
    value saved at check 1, 2, 4, 8, ... (Brent's cycle detection). Both shortcuts give
    the counts of the plain loop exactly.
"""

import os

import numpy as np

#: Steps between two escape tests (see the module docstring).
BATCH = 16
#: Steps between two saved values of z in a batch: an orbit that left the disc is stepped
#: again from the last saved value before it left (at most this many steps).
SPACING = 4
#: Batches between two checks for an exactly periodic orbit.
PERIOD_EVERY = 4
#: Orbits iterated together (tested, replayed and refilled together, once a batch) ...
CAPACITY = 16384
#: ... in stretches of this many, each taking the whole batch of steps at once: a few
#: arrays of this many numbers fit in the processor's cache.
_TILE = 16384
#: Escaped orbits are replayed together once this many have gathered.
REPLAY_AT = 4096
#: Threads that share an image (the rows, in interleaved blocks of _BLOCK_ROWS rows).
WORKERS = min(4, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
              else os.cpu_count() or 1)
#: Images smaller than this many pixels per thread are not shared out.
_SERIAL_PIXELS = 65536
_BLOCK_ROWS = 8
#: New orbits are stepped one step at a time while more than 1/_FIRST_STEPS_UNTIL of them
#: leave at a step.
_FIRST_STEPS_UNTIL = 32
#: Pixels prepared at a time (at least; whole rows).
_CHUNK = 4096
#: An orbit that ends a batch with |z|**2 above this fraction of R**2 but not above R**2
#: is replayed at once, so that an orbit that a rounding carried back just inside |z| = R
#: is still caught (only possible for R < 4, see :func:`escape_counts`).
_FLAG = 1.0 - 1e-4
#: How far inside (in the closed-form test's units) a pixel must be to be declared interior
#: without iterating; pixels closer to the cardioid or bulb boundary are iterated.
_INTERIOR_MARGIN = 1e-12
#: Samples of the main cardioid's boundary for :func:`_far_from_known_interior`.
_CARDIOID_SAMPLES = 32768


def known_interior(cx, cy):
    """Pixels inside the main cardioid or the period-2 bulb (with a safety margin)."""
    xq = cx - 0.25
    y2 = cy * cy
    q = xq * xq + y2
    cardioid = q * (q + xq) < 0.25 * y2 - _INTERIOR_MARGIN
    xb = cx + 1.0
    bulb = xb * xb + y2 < 0.0625 - _INTERIOR_MARGIN
    return cardioid | bulb


def _far_from_known_interior(x_min, x_max, y_min, y_max):
    """True when no point of the rectangle lies inside the main cardioid or the 2-bulb.

    The rectangle lies within ``r`` (half its diagonal) of its centre c0. The bulb is the
    disc |c + 1| <= 1/4. The cardioid's boundary b(t) = e^{it}/2 - e^{2it}/4 moves at speed
    |b'(t)| = |1 - e^{it}|/2 <= 1, so with N samples every boundary point is within pi/N of
    one; if c0 is outside the cardioid and farther than r + pi/N from every sample, so is
    the whole rectangle.
    """
    c0 = complex((x_min + x_max) / 2, (y_min + y_max) / 2)
    r = float(np.hypot(x_max - x_min, y_max - y_min)) / 2
    if abs(c0 + 1.0) - 0.25 <= r:
        return False
    t = np.linspace(0.0, 2.0 * np.pi, _CARDIOID_SAMPLES, endpoint=False)
    boundary = np.exp(1j * t) / 2 - np.exp(2j * t) / 4
    if np.abs(boundary - c0).min() <= r + np.pi / _CARDIOID_SAMPLES:
        return False
    xq = c0.real - 0.25
    q = xq * xq + c0.imag * c0.imag
    return q * (q + xq) >= 0.25 * c0.imag * c0.imag  # the centre (so all) outside it


class _Orbits:
    """The live orbits, in slots 0 .. n-1; the subclasses hold z and c in one arithmetic or
    the other.

    ``advance`` takes a batch of steps and keeps z at every ``spacing``-th step of it (the
    checkpoints). ``gather`` copies the checkpoints and c of some orbits out, and
    ``resolve`` finds from those copies when the orbits left the disc.
    """

    def resolve(self, saved, steps, spacing, limit, monotone):
        """The step of the batch (1 to ``steps``; 0: none) at which each gathered orbit
        first lay outside the disc, and |z| at that step.

        The checkpoints still inside say in which stretch of ``spacing`` steps the orbit
        left; only that stretch is stepped again. ``monotone``: an orbit outside stays
        outside (true for R >= 4, see :func:`escape_counts`), so counting the checkpoints
        and steps inside suffices; otherwise only those before the first outside count.
        """
        q = steps // spacing
        m = self.size(saved)
        if q > 1:
            seg = _leading(self.inside(self.checkpoint(saved, slice(1, q)), limit), monotone)
            start = self.checkpoint(saved, seg * m + np.arange(m))
        else:
            seg, start = 0, self.checkpoint(saved, 0)
        found, modulus = self.run(start, self.c_of(saved), spacing, limit, monotone)
        if q > 1:
            found = np.where(found > 0, found + seg * spacing, 0)
            miss = np.flatnonzero(found == 0)
            if miss.size:  # no escape in that stretch (R < 4 only): step the whole batch
                part = self.select(saved, miss)
                found[miss], modulus[miss] = self.run(self.checkpoint(part, 0),
                                                      self.c_of(part), steps, limit, False)
        return found, modulus


def _leading(inside, monotone):
    """Per column of ``inside`` (rows: successive steps), how many rows are True before the
    first False."""
    if monotone:
        return np.count_nonzero(inside, axis=0)
    count = inside[0].astype(np.intp)
    for j in range(1, inside.shape[0]):
        np.logical_and(inside[j], inside[j - 1], out=inside[j])
        count += inside[j]
    return count


class _Real(_Orbits):
    """Orbits as real and imaginary float arrays, stacked as the rows of ``w`` (2, capacity),
    stepped in the C loop's roundings."""

    fields = ("x", "y", "cx", "cy", "xr", "yr")

    def __init__(self, capacity, checkpoints):
        self.w, self.cw, self.wr = (np.zeros((2, capacity)) for _ in range(3))
        (self.x, self.y), (self.cx, self.cy), (self.xr, self.yr) = self.w, self.cw, self.wr
        self.w0 = np.empty((checkpoints, 2, capacity))
        self.squares = np.empty((2, capacity))
        self.t = np.empty(capacity)

    def put(self, slots, z, c):
        self.x[slots] = self.xr[slots] = z.real
        self.y[slots] = self.yr[slots] = z.imag
        self.cx[slots], self.cy[slots] = c.real, c.imag

    def advance(self, n, steps, spacing):
        for lo in range(0, n, _TILE):  # one cache-sized stretch of orbits after the other
            hi = min(n, lo + _TILE)
            w, c, squares = self.w[:, lo:hi], self.cw[:, lo:hi], self.squares[:, lo:hi]
            x, y, t = w[0], w[1], self.t[lo:hi]
            for i in range(steps // spacing):
                np.copyto(self.w0[i, :, lo:hi], w)
                for _ in range(spacing):  # the C loop's operations, two rows at a time:
                    np.multiply(w, w, out=squares)          # x*x, y*y
                    np.add(x, x, out=t)                     # 2*x, exact
                    np.multiply(t, y, out=y)                # (2*x)*y
                    np.subtract(squares[0], squares[1], out=x)  # x*x - y*y
                    np.add(w, c, out=w)                     # ... + cx, ... + cy

    def modulus2(self, n, out):
        squares = np.multiply(self.w[:, :n], self.w[:, :n], out=self.squares[:, :n])
        return np.add(squares[0], squares[1], out=out)

    def gather(self, rows):
        capacity = self.x.size
        at = rows + 2 * capacity * np.arange(self.w0.shape[0])[:, None]
        flat = self.w0.reshape(-1)
        return (np.take(flat, at), np.take(flat, at + capacity), self.cx[rows], self.cy[rows])

    @staticmethod
    def size(saved):
        return saved[2].size

    @staticmethod
    def select(saved, which):
        x0, y0, cx, cy = saved
        return x0[:, which], y0[:, which], cx[which], cy[which]

    @staticmethod
    def join(parts):
        return tuple(np.concatenate(p, axis=-1) for p in zip(*parts))

    @staticmethod
    def checkpoint(saved, which):
        """Checkpoint ``which`` (an int, a slice of them, or flat positions) of each orbit."""
        x0, y0 = saved[0], saved[1]
        if isinstance(which, np.ndarray):
            return np.take(x0, which), np.take(y0, which)
        return x0[which], y0[which]

    @staticmethod
    def c_of(saved):
        return saved[2], saved[3]

    @staticmethod
    def inside(z, limit):
        x, y = z
        return x * x + y * y <= limit

    @staticmethod
    def run(z, c, steps, limit, monotone):
        """Step the orbits ``z`` again; as :meth:`_Orbits.resolve`, for one stretch."""
        (x0, y0), (cx, cy) = z, c
        m = x0.size
        x, y = np.empty((steps + 1, m)), np.empty((steps + 1, m))
        x[0], y[0] = x0, y0
        x2, y2, t = np.empty(m), np.empty(m), np.empty(m)
        for j in range(steps):
            np.multiply(x[j], x[j], out=x2)
            np.multiply(y[j], y[j], out=y2)
            np.add(x[j], x[j], out=t)
            np.multiply(t, y[j], out=y[j + 1])
            np.add(y[j + 1], cy, out=y[j + 1])
            np.subtract(x2, y2, out=x[j + 1])
            np.add(x[j + 1], cx, out=x[j + 1])
        first = _leading(x[1:] * x[1:] + y[1:] * y[1:] <= limit, monotone) + 1
        first[first > steps] = 0
        at = first * m + np.arange(m)
        return first, np.hypot(np.take(x, at), np.take(y, at))

    def periodic(self, n):
        return (self.x[:n] == self.xr[:n]) & (self.y[:n] == self.yr[:n])

    def new_reference(self, n):
        np.copyto(self.xr[:n], self.x[:n])
        np.copyto(self.yr[:n], self.y[:n])

    def park(self, rows):
        self.x[rows] = self.y[rows] = self.cx[rows] = self.cy[rows] = 0.0


def escape_counts(x, y, max_iter, smooth, radius, julia_c=None, workers=None, **tuning):
    """Escape counts of the pixels ``x[j] + i y[i]``, flattened row by row.

    Mandelbrot set (``julia_c`` None): c is the pixel and z_0 = 0; Julia set: z_0 is the
    pixel and c = ``julia_c``. Returns int32 counts (the smooth count, float64, if
    ``smooth``): the first n < ``max_iter`` with |z_n| > ``radius``, else ``max_iter``.

    ``workers`` threads (default :data:`WORKERS`) share the rows, in interleaved blocks of
    :data:`_BLOCK_ROWS`; NumPy releases the interpreter lock inside its array operations,
    so they run at the same time. ``tuning`` (``batch``, ``spacing``, ``capacity``,
    ``period_every``, ``replay_at``) overrides the module's constants; neither changes the
    result.
    """
    total = x.size * y.size
    result = np.full(total + 1, max_iter, dtype=np.float64 if smooth else np.int32)
    workers = max(1, min(workers or WORKERS, -(-total // _SERIAL_PIXELS)))
    blocks = np.arange(y.size) // _BLOCK_ROWS
    parts = [np.flatnonzero(blocks % workers == k) for k in range(workers)]
    jobs = [(x, y, rows, max_iter, smooth, radius, julia_c, result, tuning) for rows in parts]
    if workers == 1:
        _run(*jobs[0])
    else:
        import threading

        errors = []

        def work(job):
            try:
                _run(*job)
            except BaseException as error:  # re-raised below, in the caller's thread
                errors.append(error)

        threads = [threading.Thread(target=work, args=(job,), daemon=True) for job in jobs[1:]]
        for thread in threads:
            thread.start()
        work(jobs[0])
        for thread in threads:
            thread.join()
        if errors:
            raise errors[0]
    return result[:total]


def _run(x, y, rows, max_iter, smooth, radius, julia_c, result, tuning):
    """Iterate the pixels of ``rows`` (see :func:`escape_counts`) into ``result``."""
    total = x.size * y.size
    scratch = total
    limit = radius * radius
    monotone = radius >= 4.0
    capacity = max(1, min(tuning.get("capacity") or CAPACITY, rows.size * x.size))
    batch, spacing = tuning.get("batch") or BATCH, tuning.get("spacing") or SPACING
    period_every = tuning.get("period_every") or PERIOD_EVERY
    replay_at = tuning.get("replay_at") or REPLAY_AT
    if julia_c is not None and abs(julia_c) > radius:
        batch = spacing = 1  # an orbit can leave the disc and come back: test every step
    orbits = _Real(capacity, batch // spacing)
    start = 0 if julia_c is not None else 1
    index = np.full(capacity, scratch, dtype=np.intp)
    born = np.zeros(capacity, dtype=np.int64)
    s = np.empty(capacity)
    pixels = _Pixels(x, y, rows, julia_c, max_iter, start, limit, result, smooth)
    pending, waiting = [], 0

    def settle(parts):
        """Replay gathered orbits; record those that escaped within max_iter."""
        saved = orbits.join([p[0] for p in parts]) if len(parts) > 1 else parts[0][0]
        base, slots, end = (np.concatenate(a) for a in zip(*[p[1:] for p in parts]))
        found, modulus = orbits.resolve(saved, batch, spacing, limit, monotone)
        lost = found == 0
        if lost.any():  # ended the batch outside but no step outside in the replay
            found, modulus = _outside_anyway(found, modulus, end, limit, batch)
        counts = base + found
        escaped = (counts < max_iter) & (found > 0)
        _record(result, slots[escaped], counts[escaped], modulus[escaped], smooth)
        return found > 0

    n, dead, step, batches, oldest, parked = 0, 0, 0, 0, 0, []
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        while True:
            if pixels.left and (n < capacity or dead * 8 >= n):
                # Fill the parked slots, then the unused ones, with new pixels.
                free = np.concatenate(parked + [np.arange(n, capacity)])
                z, c, slots, done = pixels.take(free.size)
                used = free[:slots.size]
                orbits.put(used, z, c)
                index[used] = slots
                born[used] = step - (done - start)  # so that start + step - born = done
                oldest = min(oldest, step - (done - start))
                n += max(0, slots.size - dead)
                parked = [free[slots.size:dead]] if slots.size < dead else []
                dead = max(0, dead - slots.size)
            elif dead and dead * 2 >= n:  # no new pixels: compact
                keep = np.flatnonzero(index[:n] != scratch)
                for name in orbits.fields:
                    array = getattr(orbits, name)
                    array[:keep.size] = array[keep]
                index[:keep.size] = index[keep]
                born[:keep.size] = born[keep]
                n, dead, parked = keep.size, 0, []
                oldest = int(born[:n].min()) if n else step
            if n == dead:
                if pixels.left:
                    continue
                break
            orbits.advance(n, batch, spacing)
            step += batch
            batches += 1
            live = index[:n]
            # Orbit k has now taken start + (step - born[k]) steps.
            rows = np.flatnonzero(~(orbits.modulus2(n, s[:n]) <= limit * _FLAG))
            retired = []
            if rows.size:
                out = ~(s[rows] <= limit)
                if not out.all():  # ends near the edge, R < 4 only: replay these now
                    edge = rows[~out]
                    gone = settle([(orbits.gather(edge), start + step - batch - born[edge],
                                    live[edge], s[edge])])
                    retired.append(edge[gone])
                    rows = rows[out]
                pending.append((orbits.gather(rows), start + step - batch - born[rows],
                                live[rows], s[rows]))
                waiting += rows.size
                retired.append(rows)
                if waiting >= replay_at:
                    settle(pending)
                    pending, waiting = [], 0
            # The next two may name parked slots, or orbits retired above: filtered below.
            spent = start + step - oldest >= max_iter - 1  # some orbit may be out of steps
            if spent:  # those that never escaped within max_iter: max_iter stands
                retired.append(np.flatnonzero(born[:n] <= start + step - (max_iter - 1)))
            if batches % period_every == 0:
                periodic = np.flatnonzero(orbits.periodic(n))
                if periodic.size:
                    retired.append(periodic)  # an exactly repeating orbit never escapes
                checks = batches // period_every
                if checks & (checks - 1) == 0:  # a power of two: move the reference (Brent)
                    orbits.new_reference(n)
            for rows in retired:
                rows = rows[live[rows] != scratch]  # each slot is parked once
                orbits.park(rows)
                live[rows] = scratch
                born[rows] = step  # parked orbits never run out of iterations again
                dead += rows.size
                parked.append(rows)
            if spent:
                oldest = int(born[:n].min())
        if pending:
            settle(pending)


def _outside_anyway(found, modulus, end, limit, batch):
    """Orbits that ended the batch outside the disc with no step outside in their replay:
    the replay rounded differently from the batch (a NumPy build whose vector and remainder
    loops differ; not seen). They are taken to have left at the last step of the batch."""
    lost = (found == 0) & ~(end <= limit)
    return np.where(lost, batch, found), np.where(lost, np.sqrt(end), modulus)


def _record(result, slots, counts, modulus, smooth):
    if smooth:
        result[slots] = np.maximum(counts + 1.0 - np.log2(np.log2(modulus)), 0.0)
    else:
        result[slots] = counts


class _Pixels:
    """The pixels still to be iterated, handed out in order, after the first tests.

    For the Mandelbrot set, pixels inside the cardioid or the 2-bulb get ``max_iter`` at once
    and the others start at z_1 = c once |z_1| has been tested; for a Julia set the start is
    z_0, the pixel itself, once tested. Both tests are skipped when the whole window passes
    them (a deep zoom away from the cardioid and the bulb, inside |c| <= R).
    """

    def __init__(self, x, y, rows, julia_c, max_iter, start, limit, result, smooth):
        self.x, self.y, self.rows, self.julia_c = x, y, rows, julia_c
        self.max_iter, self.start, self.limit = max_iter, start, limit
        self.result, self.smooth = result, smooth
        self.row = 0
        self.pending = None
        self.rows_per_chunk = max(1, _CHUNK // x.size)
        x_min, x_max, y_min, y_max = x.min(), x.max(), y.min(), y.max()
        self.interior_test = julia_c is None and not _far_from_known_interior(
            x_min, x_max, y_min, y_max)
        far_x, far_y = max(-x_min, x_max), max(-y_min, y_max)
        self.start_test = not far_x * far_x + far_y * far_y <= limit  # rounding is monotone

    @property
    def left(self):
        return self.row < self.rows.size or self.pending is not None

    def _chunk(self, size):
        first = self.row
        last = min(self.rows.size, first + max(self.rows_per_chunk, -(-size // self.x.size)))
        self.row = last
        rows = self.rows[first:last, None]
        slots = (rows * self.x.size + np.arange(self.x.size)).ravel()
        z = (self.x[None, :] + 1j * self.y[rows]).ravel()
        if self.interior_test:
            keep = ~known_interior(z.real, z.imag)
            slots, z = slots[keep], z[keep]
        if self.start >= self.max_iter:  # max_iter 1 for the Mandelbrot set: no test at all
            return slots[:0], z[:0], z[:0], self.start
        if self.start_test:  # the test on z_start, in the C loop's roundings
            px, py = z.real, z.imag
            out = px * px + py * py > self.limit
            if out.any():
                _record(self.result, slots[out], self.start, np.hypot(px[out], py[out]),
                        self.smooth)
                keep = ~out
                slots, z = slots[keep], z[keep]
        c = z if self.julia_c is None else np.full(z.size, self.julia_c, dtype=complex)
        return self._first_steps(slots, z, c)

    def _first_steps(self, slots, z, c):
        """Step the new orbits one at a time, testing after every step, while many of them
        leave at each step (the outer parts of a wide view): orbits that leave within a few
        steps are not worth their place in the batched live set. Returns the rest and the
        number of steps they have taken."""
        done = self.start
        x, y, cx, cy = z.real.copy(), z.imag.copy(), c.real.copy(), c.imag.copy()
        while done < self.max_iter - 1 and slots.size:
            x2, y2 = x * x, y * y
            y = (x + x) * y + cy
            x = x2 - y2 + cx
            done += 1
            out = x * x + y * y > self.limit
            left = np.count_nonzero(out)
            if left:
                _record(self.result, slots[out], done, np.hypot(x[out], y[out]), self.smooth)
                keep = ~out
                slots, x, y, cx, cy = slots[keep], x[keep], y[keep], cx[keep], cy[keep]
            if left * _FIRST_STEPS_UNTIL < slots.size + left:
                break
        if done >= self.max_iter - 1:  # tested through max_iter - 1: all done
            slots = slots[:0]
        return slots, x + 1j * y, cx + 1j * cy, done

    def take(self, size):
        """Up to ``size`` new orbits: (z, c, their pixels, the steps they have taken)."""
        while self.pending is None or not self.pending[0].size:
            if self.row >= self.rows.size:
                self.pending = None
                empty = np.empty(0, complex)
                return empty, empty, np.empty(0, np.intp), self.start
            self.pending = self._chunk(size)
        slots, z, c, done = self.pending
        if slots.size > size:
            self.pending = (slots[size:], z[size:], c[size:], done)
            slots, z, c = slots[:size], z[:size], c[:size]
        else:
            self.pending = None
        return z, c, slots, done
