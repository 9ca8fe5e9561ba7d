"""Nonlinear steady-state curving (MIT report Chapter 4, App. F, G, H; issue 26).

``solver.curving.analyze(spec, CurveCondition(degree_of_curve=10))`` solves the vehicle of
any family that supports curving (``solver.families``: the MIT truck's front and rear truck,
the locomotives and Garg's freight car as whole assembled vehicles) on a curve and returns
wheelset positions, contact forces, L/V and the contact-patch work; the keyword form
``analyze(spec, degree_of_curve=10)`` builds the condition from the same fields.
"""

from solver.curving.analysis import analyze, check_condition
from solver.curving.condition import CurveCondition, Misalignment
from solver.curving.result import CurvingResult
from solver.curving.truck import CurvingConvergenceError

__all__ = ["CurveCondition", "CurvingConvergenceError", "CurvingResult", "Misalignment",
           "analyze",
           "check_condition"]
