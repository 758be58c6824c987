"""Comparisons and their hints (course.grading.compare): right answers pass, wrong ones get
a hint."""

import numpy as np
import pytest
import sympy

from course.grading import compare
from course.grading.sandbox import Opaque

LAM = sympy.Symbol("lambda")
M_H = sympy.Matrix([[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0], [1, 0, 0, 0]])


def test_numbers_within_tolerance_pass_and_others_get_a_hint():
    assert compare.compare_numbers(1.0, 1.0 + 1e-12) is None
    assert compare.compare_numbers(2.5, -2.5) == "off by a sign"
    assert compare.compare_numbers(2.5, 2.6) == "2.6 is not right"
    assert "expected 2.5" in compare.compare_numbers(2.5, 2.6, reveal=True)
    assert compare.compare_numbers(1.0, True) == "expected a number, got bool"
    assert compare.compare_numbers(1.0, "1") == "expected a number, got str"
    assert compare.compare_numbers(1.0, float("nan")) == "your answer is NaN"


def test_arrays_shape_entry_transpose_and_sign():
    expected = np.array(M_H.tolist(), dtype=float)
    assert compare.compare_arrays(expected, expected.tolist()) is None
    assert compare.compare_arrays(expected, expected[:3]) == \
        "wrong shape: expected (4, 4), got (3, 4)"
    assert compare.compare_arrays(expected, expected.T) == \
        "your matrix is the transpose of the expected one"
    assert compare.compare_arrays(expected, -expected) == "off by a sign"
    off = expected.copy()
    off[1, 2] += 1
    off[3, 0] = 7
    hint = compare.compare_arrays(expected, off)
    assert hint == "entry [1, 2] is off (and 1 other entry)"
    assert "-2" not in hint  # the value of the entry is not given away
    assert compare.compare_arrays(expected, "matrix").startswith("expected an array")
    nan = expected.copy()
    nan[0, 1] = np.nan
    assert compare.compare_arrays(expected, nan) == "entry [0, 1] is NaN"


def test_revealed_array_hint_shows_both_results():
    hint = compare.compare_arrays(np.array([0.0, 1.0]), np.array([0.5, 1.0]), reveal=True)
    assert hint == "got [0.5, 1. ], expected [0., 1.]"


def test_sympy_matrix_answers_exact_or_numeric():
    assert compare.compare_values(M_H, M_H.T.T) is None
    assert compare.compare_values(M_H, np.array(M_H.tolist(), dtype=float)) is None
    assert compare.compare_values(M_H, M_H.T) == \
        "your matrix is the transpose of the expected one"


def test_expressions_simplify_the_difference_and_rename_lambda():
    expected = 3 * LAM * (1 - LAM) ** 2
    real_lam = sympy.Symbol("lambda", real=True)
    assert compare.compare_expressions(expected, 3 * real_lam * (1 - real_lam) ** 2) is None
    greek = sympy.Symbol("λ")
    assert compare.compare_expressions(expected, sympy.expand(3 * greek * (1 - greek) ** 2)) \
        is None
    assert compare.compare_expressions(expected, -expected) == "off by a sign"
    assert compare.compare_expressions(expected, 3 * LAM * (1 - LAM) ** 3) == \
        "your expression has degree 4 in lambda; this one should have degree 3"
    x = sympy.Symbol("x")
    assert "uses x" in compare.compare_expressions(expected, 3 * x * (1 - x) ** 2)
    assert "not text" in compare.compare_expressions(expected, "3*lambda*(1-lambda)**2")
    assert compare.compare_expressions(expected, 3 * LAM ** 2 * (1 - LAM)) == \
        "your expression differs from the expected one"


def test_floats_in_an_expression_are_accepted():
    assert compare.compare_expressions(LAM ** 2 / 2, 0.5 * LAM ** 2) is None


def test_symbolic_matrix_entry_off():
    expected = sympy.Matrix([[1 - LAM, LAM]])
    hint = compare.compare_expressions(expected, sympy.Matrix([[1 - LAM, 2 * LAM]]))
    assert hint == "entry [0, 1] is off"


def test_choices_and_classifications():
    options = ("interpolating", "approximating")
    assert compare.compare_choice("approximating", " Approximating ", options) is None
    assert compare.compare_choice("approximating", "interpolating", options) == \
        "'interpolating' is not right"
    assert "not one of the options" in compare.compare_choice("approximating", "smooth",
                                                              options)
    classes = {"Bézier curve": "approximating", "natural spline": "interpolating"}
    assert compare.compare_choice(classes, {"bézier curve": "approximating",
                                            "natural spline": "interpolating"}, options) is None
    wrong = {"Bézier curve": "interpolating", "natural spline": "interpolating"}
    assert compare.compare_choice(classes, wrong, options) == "1 of 2 classifications are wrong"
    assert compare.compare_choice(classes, {"natural spline": "interpolating"}, options) == \
        "not classified: 'Bézier curve'"
    assert compare.compare_choice({"a", "b"}, ["a", "c"], ("a", "b", "c")) == \
        "1 of your choices is wrong; 1 right choice is missing"


def test_opaque_and_containers():
    assert compare.compare_values(1.0, Opaque("generator", "<generator>")) == \
        "expected a number, got a generator object"
    assert compare.compare_values((1, 2.0), (1, 2.0)) is None
    assert compare.compare_values((1, 2.0), (1, 3.0)) == "item 1: 3.0 is not right"
    assert compare.compare_values((1, 2.0), [1]) == "expected 2 items, got 1"


@pytest.mark.parametrize("expr", [sympy.sin(LAM) ** 2 + sympy.cos(LAM) ** 2 - 1,
                                  (LAM ** 2 - 1) / (LAM - 1) - LAM - 1])
def test_is_zero_settles_identities(expr):
    assert compare.is_zero(expr)
    assert not compare.is_zero(expr + LAM / 1000)
