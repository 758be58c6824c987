"""Items of ``06-bsplines.ipynb`` (sections 7.5, 7.5.1, 7.5.2, eq. 7.16-7.17)."""

import numpy as np

import course
from course.grading.items import Notebook, case
from course.grading.misconceptions import Misconception, chose, includes, item_of, teach

NOTEBOOK = Notebook("06-bsplines")

#: The clamped cubic knots of PITFALLS' worked example: 7 control points, order 4.
CLAMPED = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 4.0, 4.0]


def _curve(n_control, order, knots="open-uniform"):
    knots = knots if isinstance(knots, str) else np.asarray(knots, dtype=float)
    return course.bspline.BSplineCurve(np.zeros((n_control, 2)), order=order, knots=knots)


def _unit_curve(i, order, knots):
    """The curve whose control points are 0 except P_i = (1, 0): its x is B_{i,d}."""
    n_control = len(knots) - order
    points = np.zeros((n_control, 2))
    points[i, 0] = 1.0
    return course.bspline.BSplineCurve(points, order=order,
                                       knots=np.asarray(knots, dtype=float))


def _derivative_reference(i, order, knots, lam):
    return float(_unit_curve(i, order, knots)(lam, 1)[0])


def _smooth_at(i, order, knots, lam):
    """Whether dB_{i,d}/dλ is continuous at lam (so the value asked for is defined)."""
    left = _derivative_reference(i, order, knots, lam - 1e-9)
    right = _derivative_reference(i, order, knots, lam + 1e-9)
    return abs(left - right) < 1e-6


#: Uneven knots with a double interior knot: order 4 on [0, 5], 8 control points.
UNEVEN = [0.0, 0.0, 0.0, 0.0, 0.7, 1.5, 1.5, 3.2, 5.0, 5.0, 5.0, 5.0]


def _derivative_cases(rng):
    cases = [
        case(3, 4, CLAMPED, 1.0),          # an interior knot of the cubic: C² there
        case(2, 3, [0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0], 1.0),   # quadratic, at a knot
        case(1, 3, [0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0], 0.5),
        case(0, 4, CLAMPED, 0.0),          # the start: B_0 falls with slope -3
        case(2, 4, UNEVEN, 0.7),           # uneven spans, at a simple knot
        case(4, 4, UNEVEN, 2.4),
    ]
    while len(cases) < 10:
        order = int(rng.integers(3, 6))
        inner = np.sort(rng.uniform(0.2, 4.8, 4)).round(2)
        knots = np.concatenate([np.zeros(order), inner, np.full(order, 5.0)]).tolist()
        i = int(rng.integers(0, len(knots) - order))
        lam = float(rng.uniform(0, 5))
        if _smooth_at(i, order, knots, lam):
            cases.append(case(i, order, knots, lam))
    return cases


def _basis(i, order, t, lam, base_case="half-open"):
    """B_{i,d}(lam) by eq. 7.17 (for the models of mistakes; the reference is the library)."""
    if order == 1:
        if base_case == "closed":
            return 1.0 if t[i] <= lam <= t[i + 1] else 0.0
        last = max(j for j in range(len(t) - 1) if t[j] < t[j + 1])
        return 1.0 if t[i] <= lam < t[i + 1] or (i == last and lam == t[i + 1]) else 0.0
    value = 0.0
    if t[i + order - 1] > t[i]:
        value += (lam - t[i]) / (t[i + order - 1] - t[i]) * _basis(i, order - 1, t, lam,
                                                                   base_case)
    if t[i + order] > t[i + 1]:
        value += (t[i + order] - lam) / (t[i + order] - t[i + 1]) * _basis(
            i + 1, order - 1, t, lam, base_case)
    return value


def _derivative_model(base_case="half-open", factor="degree", sign=1):
    """dB_{i,d}/dλ with one mistake switched on (for the misconceptions below)."""
    def basis(i, order, t, lam):
        return _basis(i, order, t, lam, base_case)

    def derivative(i, order, knots, lam):
        t = [float(k) for k in knots]
        scale = order - 1 if factor == "degree" else order
        value = 0.0
        if t[i + order - 1] > t[i]:
            value += sign * basis(i, order - 1, t, lam) / (t[i + order - 1] - t[i])
        if t[i + order] > t[i + 1]:
            value -= sign * basis(i + 1, order - 1, t, lam) / (t[i + order] - t[i + 1])
        return scale * value

    return derivative


teach(NOTEBOOK.function(
    "bspline-basis-derivative", 3,
    name="basis_derivative",
    reference=_derivative_reference,
    cases=_derivative_cases,
    forbidden=["course.bspline:cox_de_boor", "course.bspline:BSplineCurve"],
    hints=[
        "Differentiate the recursion once: the slope of an order-d function is made of the "
        "two order-(d-1) functions it blends, each divided by the width of its own support",
        "dB_{i,d}/dλ = (d-1) [B_{i,d-1} / (λ_{i+d-1} - λ_i) - B_{i+1,d-1} / (λ_{i+d} - "
        "λ_{i+1})], a term with a zero width dropped; the B_{·,d-1} come from your own "
        "Cox-de Boor recursion with the half-open base case",
    ],
    covers=("7.8.8", "7.8.3", "7.0.4"),
),
    Misconception(
        "your order-1 functions use closed spans [λ_i, λ_{i+1}] (the chapter's printed "
        "base case of eq. 7.17): at an interior knot two of them are 1, the order-(d-1) "
        "functions sum to 2 there and the slope comes out wrong; make every span half-open"
        " except the last one of positive width",
        model=_derivative_model(base_case="closed")),
    Misconception(
        "the factor in front is the degree d-1, not the order d: the slope of a degree-(d-1)"
        " piece carries d-1, as n(P_1 - P_0) does for a Bézier curve of degree n",
        model=_derivative_model(factor="order")),
    Misconception(
        "the two terms have the wrong signs: B_{i,d} rises where B_{i,d-1} is non-zero "
        "(first term +) and falls where B_{i+1,d-1} is (second term -)",
        model=_derivative_model(sign=-1)),
)


def _clamped_reference(breaks, order):
    breaks = [float(b) for b in breaks]
    if len(breaks) < 2 or any(b >= c for b, c in zip(breaks, breaks[1:])):
        raise ValueError("breaks must be at least two strictly increasing numbers")
    if order < 2:
        raise ValueError("order d must be at least 2")
    return np.array([breaks[0]] * (order - 1) + breaks + [breaks[-1]] * (order - 1))


def _clamped_cases(rng):
    cases = [case([0.0, 1.0], 2), case([0.0, 1.0, 2.0, 3.0], 4),
             case([0.0, 0.4, 1.7, 2.0], 3), case([-1.0, 0.5, 0.75, 3.0, 10.0], 4),
             case([2.0, 3.0, 5.5], 5)]
    for order in (3, 4):
        breaks = np.sort(rng.uniform(-3, 3, 5)).round(3).tolist()
        cases.append(case(breaks, order))
    cases += [case([0.0, 2.0, 1.0], 3),          # not increasing: no knot vector
              case([1.0, 1.0, 2.0], 3)]          # a repeated break is not a break
    return cases


def _clamped_with(ends=None, interior=1, unit=False):
    def knots(breaks, order):
        b = [float(x) for x in breaks]
        if len(b) < 2 or any(x >= y for x, y in zip(b, b[1:])):
            raise ValueError("breaks")
        repeat = order if ends is None else ends(order)
        inner = [x for x in b[1:-1] for _ in range(interior)]
        out = np.array([b[0]] * repeat + inner + [b[-1]] * repeat)
        return (out - b[0]) / (b[-1] - b[0]) if unit else out
    return knots


teach(NOTEBOOK.function(
    "bspline-clamped-knots", 2,
    name="clamped_knots",
    reference=_clamped_reference,
    cases=_clamped_cases,
    forbidden=["course.bspline:knot_vector", "course.bspline:BSplineCurve"],
    hints=[
        "The knots between the domain's ends are the breakpoints where the pieces meet; "
        "only the two end knots are repeated, as often as it takes for one blending "
        "function to be 1 at each end",
        "The domain is λ_{d-1} ... λ_{n+1}: the first break appears d times (indices 0 ... "
        "d-1), each interior break once, the last break d times; check the breaks first "
        "and raise ValueError when they do not increase strictly",
    ],
    covers=("7.8.8", "7.0.4"),
),
    Misconception(
        "the end breaks are repeated d-1 times (the degree) instead of d (the order): then "
        "the domain λ_{d-1} ... λ_{n+1} starts on a knot that is not repeated enough and the"
        " curve does not start at P_0",
        model=_clamped_with(ends=lambda order: order - 1)),
    Misconception(
        "the end breaks are repeated d+1 times: one copy too many makes a blending function"
        " identically 0 and the count n+1+d of knots is off",
        model=_clamped_with(ends=lambda order: order + 1)),
    Misconception(
        "the interior breaks are doubled: an interior knot of multiplicity 2 lowers the "
        "continuity there from C^{d-2} to C^{d-3}; a plain break appears once",
        model=_clamped_with(interior=2)),
    Misconception(
        "the knots were rescaled to [0, 1]: the breaks are given in the curve's own "
        "parameter, keep their values (uneven spacing included)",
        model=_clamped_with(unit=True)),
)


def _domain_cases(rng):
    return [case(CLAMPED, 4), case([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0], 3),
            case([0.0, 0.0, 1.0, 2.0, 2.0], 2), case([0.0, 0.0, 0.0, 1.0, 1.0, 1.0], 3),
            case([0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0], 4)]


NOTEBOOK.function(
    "bspline-domain", 2,
    name="bspline_domain",
    reference=lambda knots, order: _curve(len(knots) - order, order, knots).domain,
    cases=_domain_cases,
    forbidden=["course.bspline:BSplineCurve"],
    hints=[
        "Only part of the knot range has a full set of d blending functions",
        "With n+1 control points and order d the domain runs from λ_{d-1} to λ_{n+1}",
    ],
    covers=("7.8.8", "7.0.4"),
)


def _closed_curve(points, order):
    """The closed uniform B-spline: P_0 ... P_{d-2} repeated after P_n, uniform knots."""
    points = np.asarray(points, dtype=float)
    wrapped = np.vstack([points, points[:order - 1]])
    return course.bspline.BSplineCurve(wrapped, order=order, knots="uniform")


def _closed_reference(points, order, lam):
    return _closed_curve(points, order)(lam + order - 1)


def _closed_cases(rng):
    square = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]
    cases = [case(square, 3, 0.5), case(square, 3, 0.0), case(square, 3, 4.0),
             case(square, 4, 1.5),
             case([[0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [1.0, 1.0, 0.0], [0.0, 1.0, 1.0],
                   [0.5, 0.5, 2.0]], 4, 2.25)]
    for n_points, order in ((6, 3), (7, 4), (9, 5)):
        points = rng.uniform(-5, 5, size=(n_points, 3)).round(3)
        cases.append(case(points, order, float(rng.uniform(0, n_points))))
    return cases


def _closed_model(wrap=True, kind="uniform", shift=True):
    def point(points, order, lam):
        points = np.asarray(points, dtype=float)
        wrapped = np.vstack([points, points[:order - 1]]) if wrap else points
        m = len(wrapped)
        if kind == "uniform":
            t = [float(k) for k in range(m + order)]
            x = lam + (order - 1 if shift else 0)
        else:   # the clamped knots 0 ... m-d+1, stretched over 0 ... n+1
            end = m - order + 1
            t = [0.0] * order + [float(k) for k in range(1, end)] + [float(end)] * order
            x = lam * end / len(points)
        return np.array([_basis(i, order, t, x) for i in range(m)]) @ wrapped
    return point


teach(NOTEBOOK.function(
    "bspline-closed-point", 3,
    name="closed_bspline_point",
    reference=_closed_reference,
    cases=_closed_cases,
    forbidden=["course.bspline:BSplineCurve", "course.bspline:cox_de_boor"],
    hints=[
        "A closed curve has no ends: no knot may be repeated, and the last sections must "
        "blend the last control points with the first ones again",
        "Append P_0 ... P_{d-2} after P_n (d-1 points), take uniform knots 0, 1, 2, ..., "
        "and evaluate eq. 7.16 at λ + (d-1), since the domain of the wrapped curve starts "
        "at λ_{d-1}",
    ],
    covers=("7.8.8", "7.0.4", "7.0.2"),
),
    Misconception(
        "open-uniform (clamped) knots pin the curve to its first and last control point, "
        "so it cannot close smoothly: a closed curve uses uniform knots with no repeats",
        model=_closed_model(kind="open-uniform")),
    Misconception(
        "no control points were wrapped around: with P_0 ... P_n alone the curve has n-d+2 "
        "sections and never blends P_n with P_0; append the first d-1 points after P_n",
        model=_closed_model(wrap=False)),
    Misconception(
        "λ was used as the knot parameter directly: the wrapped curve's domain starts at "
        "λ_{d-1} = d-1, so shift λ by d-1 before evaluating eq. 7.16",
        model=_closed_model(shift=False)),
)

#: Section 7.5.2's counts on uneven knots: 8 control points, order 3, a double knot at 2.
COUNT_KNOTS = [0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 3.0, 4.0, 5.0, 5.0, 5.0]


def _counts():
    curve = _curve(8, 3, COUNT_KNOTS)
    simple = curve.order - 2
    double = curve.order - 1 - 2
    sections = len(curve.breaks) - 1
    return (curve.degree, simple, double, sections, curve.order,
            len(curve.segments_affected_by(3)))


teach(NOTEBOOK.value(
    "bspline-property-counts", 3,
    expected=_counts,
    hints=[
        "Properties (a)-(d) of 7.5.2 assume simple knots: ask what changes where two knots "
        "coincide (smoothness there, and the span between them)",
        "Continuity at a knot of multiplicity m is C^{d-1-m}; a span of zero width is not "
        "a section of the curve; a control point's function covers d knot spans, which may"
        " include an empty one",
    ],
    covers=("7.8.8", "7.0.4"),
),
    Misconception(
        "the degree was taken as the order d: the pieces have degree d-1",
        when=lambda got: len(got) == 6 and got[0] == 3),
    Misconception(
        "the continuity at the double knot was taken as at a simple knot: a knot of "
        "multiplicity m gives C^{d-1-m}, so a double knot loses one more derivative",
        when=lambda got: len(got) == 6 and got[2] == got[1]),
    Misconception(
        "the span of zero width between the two copies of the double knot was counted as "
        "a section: a section is a knot span of positive width inside the domain",
        when=lambda got: len(got) == 6 and got[3] == 6),
    Misconception(
        "P_3 was given d sections as at simple knots: one of the d spans under B_{3,d} has "
        "zero width here, so it is no section",
        when=lambda got: len(got) == 6 and got[5] == 3),
)


def _affected_cases(rng):
    return [case(0, 7, 4), case(6, 7, 4), case(3, 7, 4), case(2, 5, 2), case(4, 10, 3),
            case(5, 6, 6)]


NOTEBOOK.function(
    "bspline-sections-affected", 2,
    name="sections_affected",
    reference=lambda i, n_control, order: _curve(n_control, order).segments_affected_by(i),
    cases=_affected_cases,
    forbidden=["course.bspline:BSplineCurve"],
    hints=[
        "B_{i,d} is non-zero on d consecutive knot spans only",
        "Take the spans [λ_k, λ_{k+1}) for k = i ... i+d-1, keep those of positive width "
        "inside the domain, and number them as sections from the start of the domain",
    ],
    covers=("7.8.8", "7.0.4"),
)

SPECIAL_OPTIONS = ("the Bézier curve of the same control points",
                   "the natural spline through the same points",
                   "the control graph itself",
                   "a curve of degree n+1")

NOTEBOOK.choice(
    "bspline-bezier-case", 1,
    answer=SPECIAL_OPTIONS[0],
    options=SPECIAL_OPTIONS,
    hints=[
        "What happens when the order is as large as it can be, d = n+1?",
        "Try it: compare BSplineCurve(P, order=len(P)) with BezierCurve(P)",
    ],
    covers=("7.8.8", "7.0.3", "7.0.4"),
)

ENDPOINT_OPTIONS = ("P_0", "P_1", "P_5", "P_6", "none of them", "all of them")

NOTEBOOK.choice(
    "bspline-endpoints", 1,
    answer={"P_0", "P_6"},
    options=ENDPOINT_OPTIONS,
    hints=[
        "Which blending functions are non-zero at the two ends of the domain?",
        "With open-uniform knots only B_{0,d} is non-zero (and equals 1) at the start and "
        "only B_{n,d} at the end",
    ],
    covers=("7.8.8", "7.0.2", "7.0.4"),
)

NOTEBOOK.manual(
    "bspline-explain", 3,
    rubric=[
        ("definition", 1,
         "$P(\\lambda) = \\sum_i P_i \\, B_{i,d}(\\lambda)$ on a non-decreasing knot vector, "
         "order $d$, the Cox-de Boor recursion (eq. 7.16, 7.17) and the domain "
         "$\\lambda_{d-1} \\le \\lambda \\le \\lambda_{n+1}$"),
        ("properties", 1.5,
         "the four properties of 7.5.2 (degree $d - 1$ and $C^{d-2}$, one function per "
         "control point, $d$ points per section, at most $d$ sections per point) with why each is "
         "useful"),
        ("bezier-drawbacks", 0.5,
         "the two Bézier drawbacks it removes: the degree tied to the number of points and"
         " the global influence of each point"),
    ],
    covers=("7.8.8", "7.0.4"),
)


def _domain_model(start=0, end=1):
    def domain(knots, order):
        n_control = len(knots) - order
        if start is None:
            return (float(knots[0]), float(knots[-1]))
        return (float(knots[order - 1 + start]), float(knots[n_control - 1 + end]))
    return domain


teach(item_of(NOTEBOOK, "bspline-domain"),
      Misconception("the indices are one too high: knots count from λ_0, so the domain is "
                    "λ_{d-1} ... λ_{n+1}, not λ_d ... λ_{n+2}",
                    model=_domain_model(start=1, end=2)),
      Misconception("the whole knot range is not the domain: near its ends fewer than d "
                    "blending functions are non-zero and they do not sum to 1",
                    model=_domain_model(start=None)),
      Misconception("the domain ends at λ_{n+1}, one knot after λ_n: with n+1 control points "
                    "the last full set of d functions ends there",
                    model=_domain_model(start=0, end=0)))


def _affected_model(mistake):
    def affected(i, n_control, order):
        n = n_control - 1
        if mistake == "all":
            return list(range(i, i + order))
        if mistake == "short":
            return [j for j in range(i, i + order - 1) if order - 1 <= j <= n]
        return [j for j in range(i - order // 2, i + order // 2 + 1) if order - 1 <= j <= n]
    return affected


teach(item_of(NOTEBOOK, "bspline-sections-affected"),
      Misconception("spans outside the domain are no sections: keep only j = d-1 ... n",
                    model=_affected_model("all")),
      Misconception("B_{i,d} is non-zero on d spans, λ_i ... λ_{i+d}: one span is missing",
                    model=_affected_model("short")),
      Misconception("the support of B_{i,d} starts at λ_i and runs to the right: the spans are"
                    " j = i ... i+d-1, not spans centred on i",
                    model=_affected_model("centred")))

teach(item_of(NOTEBOOK, "bspline-bezier-case"),
      Misconception("a B-spline curve is approximating at any order; the natural spline "
                    "passes through its points",
                    when=chose(SPECIAL_OPTIONS[1])),
      Misconception("the control graph is the lowest case, order 2 (degree 1); d = n+1 is the "
                    "highest order",
                    when=chose(SPECIAL_OPTIONS[2])),
      Misconception("order d means degree d-1: with d = n+1 the degree is n",
                    when=chose(SPECIAL_OPTIONS[3])))

teach(item_of(NOTEBOOK, "bspline-endpoints"),
      Misconception("a B-spline is approximating: its inner control points pull the curve "
                    "without lying on it (several blending functions, each below 1, are "
                    "non-zero there)",
                    when=includes("all of them")),
      Misconception("P_1 and P_5 are approached, not met: open-uniform knots make only one "
                    "blending function equal to 1, and only at the ends of the domain",
                    when=lambda got: includes("P_1")(got) or includes("P_5")(got)),
      Misconception("repeating the end knots d times makes one blending function equal to 1 at"
                    " each end of the domain: which control points does that pin the curve to?",
                    when=includes("none of them")))


#: The B-spline explorer's task: 8 points, order 4, uniform knots to start with.
START_POINTS = [[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [6.0, 1.0], [7.0, 3.0],
                [8.5, 1.0], [10.0, 2.5]]
START_ORDER = 4


def _start_state(answer):
    """The explorer's state, or a knot list (with the task's points and order)."""
    if isinstance(answer, dict):
        return answer
    return {"points": START_POINTS, "order": START_ORDER, "knots": list(answer)}


def _start_curve(state):
    state = _start_state(state)
    return course.bspline.BSplineCurve(np.asarray(state.get("points", START_POINTS), float),
                                       order=int(state.get("order", START_ORDER)),
                                       knots=np.asarray(state["knots"], dtype=float))


def _validate_start(state):
    state = _start_state(state)
    if int(state.get("order", START_ORDER)) != START_ORDER:
        return f"keep the order d = {START_ORDER}; change the knots"
    if not np.allclose(np.asarray(state.get("points", START_POINTS), float), START_POINTS):
        return "keep the control points where they are; change the knots"
    curve = _start_curve(state)
    start = curve(curve.domain[0])
    gap = float(np.linalg.norm(start - np.asarray(START_POINTS[0])))
    # rounding of one evaluation, relative to the curve's size (about 10)
    return None if gap <= 1e-8 else "the curve does not start at P_0 yet"


def _leading_copies(state):
    knots = np.asarray(_start_state(state)["knots"], dtype=float)
    return int(np.count_nonzero(knots == knots[0]))


teach(NOTEBOOK.explorer(
    "bspline-start-explorer", 2,
    validate=_validate_start,
    hints=[
        "The curve starts where its domain starts, λ_{d-1}: make one blending function "
        "equal to 1 there",
        "B_{0,d}(λ_{d-1}) = 1 when the first knot is repeated often enough: how many copies"
        " does order d need? Edit the knot text box, not the order",
    ],
    covers=("7.8.8", "7.0.4"),
),
    Misconception("the order was lowered: at order 2 the curve is the control graph, which "
                  "starts at P_0 with any knots; keep d = 4 and change the knots",
                  when=lambda s: int(_start_state(s).get("order", START_ORDER)) < START_ORDER),
    Misconception("the first knot is repeated d-1 times (the degree): it takes d copies, the "
                  "order, for B_{0,d} to be 1 where the domain starts",
                  when=lambda s: _leading_copies(s) == START_ORDER - 1),
    Misconception("with no repeated first knot the curve starts at a blend of P_0 ... P_{d-2}"
                  ": repeat the first knot",
                  when=lambda s: _leading_copies(s) == 1),
)
