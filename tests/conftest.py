"""Shared fixtures: the paper's stick-and-tube models and small test worlds."""

from __future__ import annotations

from pathlib import Path

import pytest

from toolwise.problems import stick_tube
from toolwise.strips.domain import Domain, Problem
from toolwise.strips.pddl_read import load_domain, read_problem

DATA = Path(__file__).parent / "data"


@pytest.fixture
def apriori() -> Domain:
    """The a-priori stick-and-tube actions of the paper's Figure 2."""
    return stick_tube.apriori_domain()


@pytest.fixture
def learned() -> Domain:
    """Figure 2 plus the hand-written push-from-tube of Figure 3 (test data)."""
    return load_domain(DATA / "pddl" / "stick_tube_learned.pddl")


def sticks_problem(
    domain: Domain, sticks: dict[str, tuple[float, float]], tube: tuple[float, float] = (0.5, 0.1)
) -> Problem:
    """A reward in a tube of (length, width), with sticks of (length, width)."""
    names = " ".join(sticks)
    values = " ".join(f"(= (length {n}) {ln}) (= (width {n}) {w})" for n, (ln, w) in sticks.items())
    text = f"""(define (problem sticks) (:domain stick-tube)
      (:objects reward - box {names} - stick tube1 - tube)
      (:init (empty gripper) (in reward tube1) (= (length tube1) {tube[0]})
             (= (width tube1) {tube[1]}) {values})
      (:goal (holding robot reward)))"""
    return read_problem(text, domain)


def carry_problem(n: int) -> Problem:
    """Carry ``n`` balls from one room to another, one at a time."""
    domain = load_domain(DATA / "pddl" / "carry.pddl")
    balls = " ".join(f"b{i}" for i in range(n))
    init = " ".join(f"(at b{i} rooma)" for i in range(n))
    goal = " ".join(f"(at b{i} roomb)" for i in range(n))
    return read_problem(
        f"(define (problem carry-{n}) (:domain carry) (:objects rooma roomb - room {balls} - ball)"
        f" (:init (at-robot rooma) (free) {init}) (:goal (and {goal})))",
        domain,
    )
