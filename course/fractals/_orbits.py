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

Replaying the orbits that left (integer counts)
    During a batch z is saved every ``SPACING`` steps (the checkpoints). An orbit outside at
    the end (or overflowed to inf or NaN, which compares as outside) has its checkpoints
    and c copied out and is retired; once ``REPLAY_AT`` of them have gathered, they are
    replayed together: the last checkpoint still inside says in which stretch of
    ``SPACING`` steps the orbit left, that stretch is stepped again with the same array
    operations, and the first step past R gives the count and the z_n of the smooth value.

Smooth counts read a few steps late (R >= 4)
    Past a large radius the smooth count hardly depends on the step at which it is read
    (:func:`_smooth_batch`), so smooth counts are not replayed: a batch is
    ``SMOOTH_CHECKPOINTS`` stretches of at most ``SMOOTH_BATCH`` steps, short enough that
    |z| cannot overflow within a stretch, and the count is read at the first checkpoint
    (or the batch's end) outside, at most ``SMOOTH_BATCH - 1`` steps after the first step
    outside (a change below 1e-5 of a band). Only orbits that may have left just before or
    just after ``max_iter`` are replayed.

A fixed set of live orbits
    New orbits first take single steps, each tested, for as long as more than one in
    ``_FIRST_STEPS_UNTIL`` of them leaves at a step (the outer parts of a wide view, where
    most orbits leave within a few steps); the others join the live set.
    ``CAPACITY`` orbits are iterated together, in stretches of ``_TILE`` whose arrays fit in
    the processor's cache. A retired orbit is parked at z = c = 0, where it rests; when an
    eighth of the slots are parked, they are refilled with new pixels (each orbit remembers
    the step at which it entered, so orbits that entered at different times share the
    batches). Every array operation therefore works on thousands of orbits, also when most
    pixels of a deep zoom are done and a few still run. Large images can be shared out
    between ``workers`` threads (NumPy releases Python's interpreter lock inside its
    operations), but by default (:data:`WORKERS`) one thread does it all: measured, it is
    faster.

Complex arithmetic, and what it changes
    z and c are complex arrays, and a step is two calls, ``np.square(z, out=z); z += c``
    (the seven real operations of the C loop, ``benchmarks/mandelbrot_ref.c``, take 2.2
    times as long; ``np.square`` gives the bits of ``z * z`` about 6 % faster).
    NumPy's complex square may fuse the multiply and subtraction of ``x*x - y*y`` into one
    rounding (FMA), in its vector loop but not always in its remainder loop, so a sample's
    last digit may depend on the processor and even on the array's length. Deep in a zoom
    such differences grow along the chaotic orbits: at zoom 1e5, 0.5 % of the samples end
    more than half a band from the C loop's count. Neither rounding is the exact orbit;
    ``tests/test_fractals_oracle.py`` checks on random samples against 50-digit arithmetic
    that the course is wrong no more often than the C loop. In shallow views the counts
    equal the C loop's on more than 99.9 % of the pixels.

The first steps of a deep window
    In a window of half-diagonal below ``_series.MAX_RADIUS`` every sample's first N steps
    are replaced by a series in c - c_0 about a tile's centre c_0
    (:mod:`course.fractals._series`): each tile's samples start at z_N.

Shortcuts
    Pixels inside the main cardioid or the period-2 bulb are found by a closed formula and
    not iterated; when the whole window is far from both (measured against the cardioid's
    boundary), the formula is not even evaluated. An orbit that repeats a value *exactly*
    is periodic and will never escape: every ``PERIOD_EVERY`` batches z is compared with a
    value saved at check 1, 2, 4, 8, ... (Brent's cycle detection). Both shortcuts give
    the counts of the plain loop.
"""

import functools

import numpy as np

from course.fractals import _series

#: Steps between two escape tests (see the module docstring).
BATCH = 16
#: Steps between checkpoints for smooth counts (at most; see :func:`_smooth_batch`) ...
SMOOTH_BATCH = 6
#: ... and checkpoints (stretches) per batch.
SMOOTH_CHECKPOINTS = 2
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
#: Threads that share an image (the rows, in interleaved blocks of _BLOCK_ROWS rows). One
#: by default: on the course's idle 2-core machine two threads were slower in every case
#: (zoom 4000: 0.24-0.28 s against 0.15-0.16 s for one; the many small NumPy calls of a
#: batch contend for the interpreter lock), see benchmarks/README.md.
WORKERS = 1
#: Images smaller than this many pixels per thread are not shared out.
_SERIAL_PIXELS = 65536
_BLOCK_ROWS = 8
#: New orbits are stepped one step at a time while more than 1/_FIRST_STEPS_UNTIL of them
#: leave at a step.
_FIRST_STEPS_UNTIL = 32
#: Pixels prepared at a time (at least; whole rows).
_CHUNK = 4096
#: Parked slots are refilled once they are 1/_REFILL of the live set.
_REFILL = 8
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
    if np.abs(_cardioid_boundary() - c0).min() <= r + np.pi / _CARDIOID_SAMPLES:
        return False
    xq = c0.real - 0.25
    q = xq * xq + c0.imag * c0.imag
    return q * (q + xq) >= 0.25 * c0.imag * c0.imag  # the centre (so all) outside it


@functools.cache
def _cardioid_boundary():
    """:data:`_CARDIOID_SAMPLES` points b(t) of the main cardioid's boundary (computed once)."""
    t = np.linspace(0.0, 2.0 * np.pi, _CARDIOID_SAMPLES, endpoint=False)
    return np.exp(1j * t) / 2 - np.exp(2j * t) / 4


class _Orbits:
    """The live orbits, in slots 0 .. n-1: z, c (and the reference value of the periodicity
    check) as complex arrays.

    ``advance`` takes a batch of steps and keeps z at every ``spacing``-th step of it (the
    checkpoints). ``gather`` copies the checkpoints and c of some orbits out, and
    ``resolve`` finds from those copies when the orbits left the disc.
    """

    def __init__(self, capacity, checkpoints):
        self.z, self.c, self.zr = (np.zeros(capacity, complex) for _ in range(3))
        self.saved = np.empty((checkpoints, capacity), complex)
        self.squares = np.empty((capacity, 2))

    fields = ("z", "c", "zr")

    def put(self, slots, z, c):
        self.z[slots] = self.zr[slots] = z
        self.c[slots] = c

    def advance(self, n, steps, spacing, first=0):
        """``steps`` steps of the first ``n`` orbits, saving z every ``spacing`` steps from
        checkpoint ``first`` on (checkpoint 0 is the batch's start)."""
        for lo in range(0, n, _TILE):  # one cache-sized stretch of orbits after the other
            hi = min(n, lo + _TILE)
            z, c = self.z[lo:hi], self.c[lo:hi]
            for i in range(steps // spacing):
                if i >= first:
                    np.copyto(self.saved[i, lo:hi], z)
                for _ in range(spacing):  # z -> z**2 + c (section 7.6.1), in place
                    np.square(z, out=z)
                    np.add(z, c, out=z)

    def modulus2(self, n, out):
        parts = self.z[:n].view(float).reshape(n, 2)  # the real and imaginary parts
        squares = np.multiply(parts, parts, out=self.squares[:n])
        return np.add(squares[:, 0], squares[:, 1], out=out)

    def gather(self, rows):
        return self.saved[:, rows], self.c[rows]

    def resolve(self, saved, steps, spacing, limit, monotone):
        """The step of the batch (1 to ``steps``; 0: none) at which each gathered orbit
        first lay outside the disc, and |z| at that step.

        The checkpoints still inside say in which stretch of ``spacing`` steps the orbit
        left; only that stretch is stepped again. ``monotone``: an orbit outside stays
        outside (true for R >= 4, see :func:`escape_counts`), so counting the checkpoints
        and steps inside suffices; otherwise only those before the first outside count.
        """
        points, c = saved
        q = steps // spacing
        m = c.size
        if q > 1:
            seg = _leading(_inside(points[1:q], limit), monotone)
            start = points[seg, np.arange(m)]
        else:
            seg, start = 0, points[0]
        found, modulus = _replay(start, c, spacing, limit, monotone)
        if q > 1:
            found = np.where(found > 0, found + seg * spacing, 0)
            miss = np.flatnonzero(found == 0)
            if miss.size:  # no escape in that stretch (R < 4 only): step the whole batch
                found[miss], modulus[miss] = _replay(points[0, miss], c[miss], steps, limit,
                                                     False)
        return found, modulus

    def periodic(self, n):
        return self.z[:n] == self.zr[:n]

    def new_reference(self, n):
        np.copyto(self.zr[:n], self.z[:n])

    def park(self, rows):
        self.z[rows] = self.c[rows] = 0.0


def _inside(z, limit):
    return z.real * z.real + z.imag * z.imag <= limit


def _join(parts):
    return tuple(np.concatenate(p, axis=-1) for p in zip(*parts))


def _replay(z0, c, steps, limit, monotone):
    """Step the orbits from ``z0`` again, with the batch's operations (so the batch's
    roundings); as :meth:`_Orbits.resolve`, for one stretch."""
    m = z0.size
    z = np.empty((steps + 1, m), complex)
    z[0] = z0
    for j in range(steps):
        np.square(z[j], out=z[j + 1])
        np.add(z[j + 1], c, out=z[j + 1])
    first = _leading(_inside(z[1:], limit), monotone) + 1
    first[first > steps] = 0
    return first, np.abs(z[first, np.arange(m)])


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


def escape_counts(x, y, max_iter, smooth, radius, julia_c=None, workers=None, **tuning):
    """Escape counts of the pixels ``x[j] + i y[i]``, flattened row by row.

    Mandelbrot set (``julia_c`` None): c is the pixel and z_0 = 0; Julia set: z_0 is the
    pixel and c = ``julia_c``. Returns int32 counts (the smooth count, float64, if
    ``smooth``): the first n < ``max_iter`` with |z_n| > ``radius``, else ``max_iter``.

    ``workers`` threads (default :data:`WORKERS`) share the rows, in interleaved blocks of
    :data:`_BLOCK_ROWS`; NumPy releases the interpreter lock inside its array operations,
    so they run at the same time. ``tuning`` (``batch``, ``spacing``, ``capacity``,
    ``period_every``, ``replay_at``) overrides the module's constants (for smooth counts at
    R >= 4 the batch is ``SMOOTH_CHECKPOINTS`` stretches of at most ``SMOOTH_BATCH``
    steps); ``series=False`` iterates deep windows from z_0, ``replay=True`` replays smooth
    counts to their first step outside. None of them changes more than rounding (see the
    module docstring).
    """
    total = x.size * y.size
    result = np.full(total + 1, max_iter, dtype=np.float64 if smooth else np.int32)
    workers = max(1, min(workers or WORKERS, -(-total // _SERIAL_PIXELS)))
    blocks = np.arange(y.size) // _BLOCK_ROWS
    parts = [np.flatnonzero(blocks % workers == k) for k in range(workers)]
    tiles = None
    if julia_c is None and tuning.get("series", True):
        tiles = _series.plan(x, y, max_iter, radius)
    jobs = [(x, y, rows, max_iter, smooth, radius, julia_c, result, tuning, tiles)
            for rows in parts]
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


def _run(x, y, rows, max_iter, smooth, radius, julia_c, result, tuning, tiles):
    """Iterate the pixels of ``rows`` (see :func:`escape_counts`) into ``result``."""
    total = x.size * y.size
    scratch = total
    limit = radius * radius
    monotone = radius >= 4.0
    capacity = max(1, min(tuning.get("capacity") or CAPACITY, rows.size * x.size))
    batch, spacing = tuning.get("batch") or BATCH, tuning.get("spacing") or SPACING
    period_every = tuning.get("period_every") or PERIOD_EVERY
    replay_at = tuning.get("replay_at") or REPLAY_AT
    later = smooth and monotone and not tuning.get("replay")
    if later:  # smooth counts are read at a checkpoint: short stretches, no overflow
        spacing = min(batch, _smooth_batch(radius))
        batch = spacing * SMOOTH_CHECKPOINTS
        later = spacing > 1
    if julia_c is not None and abs(julia_c) > radius:
        batch = spacing = 1  # an orbit can leave the disc and come back: test every step
        later = False
    orbits = _Orbits(capacity, batch // spacing)
    start = 0 if julia_c is not None else 1
    index = np.full(capacity, scratch, dtype=np.intp)
    born = np.zeros(capacity, dtype=np.int64)
    s = np.empty(capacity)
    pixels = _Pixels(x, y, rows, julia_c, max_iter, start, limit, result, smooth, tiles)
    pending, waiting = [], 0

    flagged = limit if monotone else limit * _FLAG

    def settle(parts):
        """Replay gathered orbits; record those that escaped within max_iter."""
        saved = _join([p[0] for p in parts]) if len(parts) > 1 else parts[0][0]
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
            if pixels.left and (n < capacity or dead * _REFILL >= n):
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
            # With smooth counts read at the checkpoints, only orbits that may pass max_iter
            # within the batch can need a replay, and so the batch's start.
            orbits.advance(n, batch, spacing,
                           first=int(later and start + step + batch - oldest < max_iter - 1))
            step += batch
            batches += 1
            live = index[:n]
            # Orbit k has now taken start + (step - born[k]) steps.
            rows = np.flatnonzero(~(orbits.modulus2(n, s[:n]) <= flagged))
            retired = []
            if rows.size and not monotone:
                out = ~(s[rows] <= limit)
                if not out.all():  # ends near the edge (R < 4): replay these now
                    edge = rows[~out]
                    gone = settle([(orbits.gather(edge), start + step - batch - born[edge],
                                    live[edge], s[edge])])
                    retired.append(edge[gone])
                    rows = rows[out]
            if rows.size and later:  # the smooth count at the first checkpoint outside
                taken, modulus2 = _first_checkpoint_outside(
                    orbits.saved, rows, s[rows], start + step - born[rows], spacing, limit)
                sure = taken <= max_iter - 1  # left at or before step max_iter - 1
                if sure.all():
                    _record_smooth2(result, live[rows], taken, modulus2)
                    retired.append(rows)
                    rows = rows[:0]
                else:
                    _record_smooth2(result, live[rows[sure]], taken[sure], modulus2[sure])
                    retired.append(rows[sure])
                    rows = rows[~sure]  # the rest are replayed: when did they leave?
            if rows.size:
                pending.append((orbits.gather(rows), start + step - batch - born[rows],
                                live[rows], s[rows]))
                waiting += rows.size
                retired.append(rows)
                if waiting >= replay_at:
                    settle(pending)
                    pending, waiting = [], 0
            # The orbits in ``retired`` are live and distinct; the next two lists may name
            # parked slots, or orbits retired above: filtered below.
            if len(retired) > 1:
                retired = [np.concatenate(retired)]
            distinct = len(retired)  # the first ``distinct`` lists need no filter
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
            for k, rows in enumerate(retired):
                if k >= distinct:
                    rows = rows[live[rows] != scratch]  # each slot is parked once
                if not rows.size:
                    continue
                orbits.park(rows)
                live[rows] = scratch
                dead += rows.size
                parked.append(rows)
            if spent:  # the oldest live orbit (parked slots keep the step they were born)
                held = born[:n][live != scratch]
                oldest = int(held.min()) if held.size else step
        if pending:
            settle(pending)


def _first_checkpoint_outside(saved, rows, end, taken, spacing, limit):
    """The steps taken at, and |z|**2 at, the first checkpoint or the batch's end outside
    the disc, for the orbits ``rows``; ``saved``: the checkpoints (rows: 0, 1, 2, ... of the
    batch; 0, its start, is not read), ``end``: their |z|**2 at the batch's end, ``taken``:
    their steps there. The orbits are known to be outside at the end (R >= 4, so they
    stay out)."""
    q = saved.shape[0]
    if q == 1:
        return taken, end
    if q == 2:  # one checkpoint, halfway: the usual case, in few operations
        middle = saved[1].take(rows)
        moduli = middle.real * middle.real
        moduli += middle.imag * middle.imag
        early = moduli > limit  # outside at the checkpoint (and so finite there)
        return taken - spacing * early, np.where(early, moduli, end)
    points = saved[1:, rows]
    moduli = points.real * points.real + points.imag * points.imag
    inside = moduli <= limit
    first = np.count_nonzero(inside, axis=0)  # the checkpoints inside come first
    early = first < q - 1
    modulus2 = end.copy()
    modulus2[early] = moduli[first[early], np.flatnonzero(early)]
    return taken - (q - 1 - first) * spacing, modulus2


def _smooth_batch(radius):
    """Steps per batch when smooth counts are read at the batch's end (R >= 4).

    Once outside a large radius R the smooth count no longer depends on the step at which
    it is read: from :math:`|z_{n+1}| = |z_n|^2 |1 + c/z_n^2|`,

    .. math:: \\mu_{n+1} - \\mu_n = -\\log_2 \\frac{\\log_2 |z_{n+1}|}{2 \\log_2 |z_n|}
              = O\\left(\\frac{|c|}{|z_n|^2 \\ln |z_n|}\\right),

    below 3e-6 of a band for |z_n| > 256. So the count of an orbit outside at the end of a
    batch is read there, without stepping it again, if |z| cannot have overflowed: the
    first step outside has |z| <= R**2 + R, and each further step squares it (doubles its
    binary logarithm), so k more steps keep it below 2**1020 while
    2**k (2 log2 R + 1) <= 1020. Returns 1 (no such batches) for a radius too large.
    """
    k = int(np.floor(np.log2(1020.0 / (2.0 * np.log2(radius) + 1.0))))
    return max(1, min(SMOOTH_BATCH, k + 1))


def _outside_anyway(found, modulus, end, limit, batch):
    """Orbits that ended the batch outside the disc with no step outside in their replay:
    the replay rounded differently from the batch (a NumPy build whose vector and remainder
    loops differ; not seen). They are taken to have left at the last step of the batch."""
    lost = (found == 0) & ~(end <= limit)
    return np.where(lost, batch, found), np.where(lost, np.sqrt(end), modulus)


def _record_smooth2(result, slots, counts, modulus2):
    """As :func:`_record` for smooth counts, from |z|**2: log2 log2 |z| = log2 log2 |z|**2 - 1,
    so no square root."""
    mu = np.log2(modulus2)
    np.log2(mu, out=mu)
    np.subtract(counts + 2.0, mu, out=mu)
    result[slots] = np.maximum(mu, 0.0, out=mu)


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
    them (a deep zoom away from the cardioid and the bulb, inside |c| <= R). In a deep zoom
    the pixels are handed out tile by tile, each tile starting at the z_N of its series
    (:mod:`course.fractals._series`).
    """

    def __init__(self, x, y, rows, julia_c, max_iter, start, limit, result, smooth, tiles):
        self.x, self.y, self.julia_c = x, y, julia_c
        self.max_iter, self.start, self.limit = max_iter, start, limit
        self.result, self.smooth = result, smooth
        self.pending = None
        # Pieces of the image: (its rows, its first and last column + 1, its series or None).
        if tiles is None:
            self.pieces = [(rows, 0, x.size, None)]
        else:
            edges = tiles.row_edges
            self.pieces = [(rows[(rows >= edges[i]) & (rows < edges[i + 1])], lo, hi, skip)
                           for i, row in enumerate(tiles.skips)
                           for lo, hi, skip in zip(tiles.col_edges[:-1], tiles.col_edges[1:],
                                                   row)]
            self.pieces = [piece for piece in self.pieces if piece[0].size]
        self.pieces.reverse()  # popped from the end
        x_min, x_max, y_min, y_max = x.min(), x.max(), y.min(), y.max()
        self.interior_test = julia_c is None and not _far_from_known_interior(
            x_min, x_max, y_min, y_max)
        far_x, far_y = max(-x_min, x_max), max(-y_min, y_max)
        self.start_test = not far_x * far_x + far_y * far_y <= limit  # rounding is monotone

    @property
    def left(self):
        return bool(self.pieces) or self.pending is not None

    def _chunk(self, size):
        rows, lo, hi, skip = self.pieces.pop()
        width = hi - lo
        count = max(1, _CHUNK // width, -(-size // width))
        if rows.size > count:  # the rest of the piece later
            self.pieces.append((rows[count:], lo, hi, skip))
            rows = rows[:count]
        rows = rows[:, None]
        slots = (rows * self.x.size + np.arange(lo, hi)).ravel()
        z = (self.x[None, lo:hi] + 1j * self.y[rows]).ravel()
        if self.interior_test:
            keep = ~known_interior(z.real, z.imag)
            slots, z = slots[keep], z[keep]
        if self.start >= self.max_iter:  # max_iter 1 for the Mandelbrot set: no test at all
            return slots[:0], z[:0], z[:0], self.start
        if skip is not None:  # z_N from the tile's series; no sample escapes by step N
            return slots, skip.start(z), z, skip.steps
        if self.start_test:  # the test on z_start
            out = ~_inside(z, self.limit)
            if out.any():
                _record(self.result, slots[out], self.start, np.abs(z[out]), self.smooth)
                keep = ~out
                slots, z = slots[keep], z[keep]
        c = z if self.julia_c is None else np.full(z.size, self.julia_c, dtype=complex)
        return self._first_steps(slots, z, c, self.start)

    def _first_steps(self, slots, z, c, done):
        """Step the new orbits one at a time, testing after every step, while many of them
        leave at each step (the outer parts of a wide view): orbits that leave within a few
        steps are not worth their place in the batched live set. Returns the rest and the
        number of steps they have taken."""
        while done < self.max_iter - 1 and slots.size:
            z = np.square(z)
            z += c
            done += 1
            out = ~_inside(z, self.limit)
            left = np.count_nonzero(out)
            if left:
                _record(self.result, slots[out], done, np.abs(z[out]), self.smooth)
                keep = ~out
                slots, z, c = slots[keep], z[keep], c[keep]
            if left * _FIRST_STEPS_UNTIL < slots.size + left:
                break
        if done >= self.max_iter - 1:  # tested through max_iter - 1: all done
            slots = slots[:0]
        return slots, z, c, done

    def take(self, size):
        """Up to ``size`` new orbits: (z, c, their pixels, the steps they have taken)."""
        while self.pending is None or not self.pending[0].size:
            if not self.pieces:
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
