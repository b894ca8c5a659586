"""``toolwise bench boundary PROBLEM``: where the robot's own body turns success to failure.

The graded truth of a problem is not an idealised concept but what the
simulated robot can do. This benchmark measures it. It watches the rival
once, explains the demonstration and takes the novel behaviour as the
learner would. Then it tries the behaviour, with the robot's own skills
(:func:`toolwise.agent.using.use_tool`, through the same trials the
experiments run), on objects swept across each of the problem's axes: for
the stick and tube, the stick's length less the tube's, and the tube's width
less the stick's. Each point runs ``runs`` times, each on an object the
problem's generator draws (a tube of another size) and in a fresh instance.

Each axis is fitted on its own (:func:`fit_axis`):

* the **band** runs from the last value below which every run failed to the
  first value from which every run worked, so it is as wide as one grid step
  where the physics is sharp, and wider where runs disagree;
* the **boundary** is where the share of successes crosses one half, read
  linearly between grid values inside the band.

A run that says nothing (the robot could not pick the tool up, the physics
diverged) is counted apart and not fitted. The peer is the idealised
concept the problem's truth module names (Figure 3's ``Ls > Lt, Ws < Wt``
for the stick and tube): on how many points it agrees with the physics.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from toolwise.bench.backends import LOCAL, Where, run_jobs
from toolwise.problems import truth_of

RUNS = 3
FIRST_SEED = 70_000


@dataclass(frozen=True)
class Fit:
    """Where one axis turns from failure to success, and how sure that is."""

    boundary: float
    band: tuple[float, float]
    monotone: bool  # every value on the failing side of the band failed, every other worked
    rising: bool = True  # success grows with the value

    def to_json(self, unit: str) -> dict[str, Any]:
        return {
            f"boundary_{unit}": round(self.boundary, 4),
            f"band_{unit}": [round(self.band[0], 4), round(self.band[1], 4)],
            "monotone": self.monotone,
            "success_grows_with_value": self.rising,
        }


def fit_axis(points: Sequence[tuple[float, Sequence[bool]]]) -> Fit:
    """Fit one axis from ``(value, outcomes)`` pairs.

    Success may grow with the value (a stick's length) or fall with it (a
    ramp's slope): the end that worked more is the success side. Values with
    no outcomes are left out. Raises ``ValueError`` when every run failed or
    every run worked, or when no end of the sweep worked every time: the
    sweep did not cross the boundary.
    """
    rows = sorted((v, sum(o) / len(o)) for v, o in points if o)
    if not rows or all(share == 0 for _, share in rows) or all(share == 1 for _, share in rows):
        raise ValueError("the sweep did not cross the boundary: widen it")
    if rows[0][1] > rows[-1][1]:  # success falls with the value: fit it mirrored
        mirrored = _fit_rising([(-v, share) for v, share in reversed(rows)])
        low, high = mirrored.band
        return Fit(-mirrored.boundary, (-high, -low), mirrored.monotone, rising=False)
    return _fit_rising(rows)


def _fit_rising(rows: Sequence[tuple[float, float]]) -> Fit:
    values = [v for v, _ in rows]
    shares = [s for _, s in rows]
    first_sure = next((i for i in range(len(rows)) if all(s == 1 for s in shares[i:])), None)
    if first_sure is None:
        raise ValueError("no end of the sweep worked every time: widen it")
    last_fail = max(
        (i for i in range(first_sure) if all(s == 0 for s in shares[: i + 1])), default=-1
    )
    low = values[last_fail] if last_fail >= 0 else values[0]
    high = values[first_sure]
    monotone = all(s in (0, 1) for s in shares) and last_fail == first_sure - 1
    boundary = (low + high) / 2
    for i in range(max(last_fail, 0), first_sure):
        (v0, s0), (v1, s1) = rows[i], rows[i + 1]
        if s0 < 0.5 <= s1:
            boundary = v0 + (v1 - v0) * (0.5 - s0) / (s1 - s0) if s1 > s0 else (v0 + v1) / 2
            break
    return Fit(boundary, (low, high), monotone)


def behaviour(problem: str, seeds: Sequence[int] = range(24)) -> Any:
    """The last novel behaviour of the rival's first demonstration among ``seeds``,
    as the learner sets it up (its earlier behaviours before it)."""
    from toolwise.agent.agent import Agent
    from toolwise.core.errors import ToolwiseError
    from toolwise.observer.traces import parse_trace
    from toolwise.problems import apriori_domain, make_scene
    from toolwise.problems.demonstration import demonstrate

    agent = Agent(None)
    agent.knowledge.apriori[problem] = apriori_domain(problem)
    for seed in seeds:
        shown = demonstrate(problem, seed)
        if not shown.outcome.success:
            continue
        demo = parse_trace(shown.trace, "the demonstration")
        scene = make_scene(problem, seed)
        prior: tuple[Any, ...] = ()
        setting = None
        for step in agent.explain(demo, problem).novel:
            setting = agent.setting(problem, demo, scene, step, prior)
            prior = (*prior, setting)
        return setting
    raise ToolwiseError(f"the {problem} rival demonstrated on none of seeds {seeds}")


def run_point(setting: Any, axis: str, value: float, run: int, seed: int) -> dict[str, Any]:
    """One run of one point: the objects the truth module makes, tried in a fresh instance."""
    from toolwise.agent.trials import Trials
    from toolwise.problems import experiment_scene

    truth = truth_of(setting.problem)
    by_role = truth.sweep_objects(axis, value, run)
    chosen: dict[str, Any] = {}
    for role, specs in by_role.items():
        # A group role (the loads) takes its demonstration names in order.
        members = sorted(n for n, r in setting.roles.items() if r == role)
        group = specs if isinstance(specs, tuple) else (specs,)
        chosen.update(zip(members, group, strict=False))
    # A truth may set the objects in the instance itself (a hook turned toward the
    # reward the instance draws); by default the problem's experiment scene does.
    scene = getattr(
        truth, "sweep_scene", lambda objects, s: experiment_scene(setting.problem, objects, s)
    )
    trials = Trials(setting, {}, scene, [], seed=seed)
    outcome = trials.attempt_objects(chosen, f"{axis}_{value}_{run}")
    ideal = bool(truth.idealised(by_role))
    return {
        "axis": axis,
        "value": value,
        "run": run,
        "label": outcome.label,
        "reason": outcome.reason,
        "idealised": ideal,
        "objects": {
            role: [s.attributes() for s in spec] if isinstance(spec, tuple) else spec.attributes()
            for role, spec in by_role.items()
        },
    }


def run_benchmark(
    problem: str = "stick-tube",
    progress: Callable[[str], None] = lambda _: None,
    runs: int | None = None,
    where: Where = LOCAL,
) -> dict[str, Any]:
    """Sweep every axis of ``problem``'s truth module (``runs`` a point: by default its
    ``SWEEP_RUNS``); the fits, the runs and the peer."""
    truth = truth_of(problem)
    runs = runs or getattr(truth, "SWEEP_RUNS", RUNS)
    if not hasattr(truth, "SWEEPS"):
        from toolwise.core.errors import InputError

        raise InputError(f"the {problem} problem has no boundary sweep yet")
    progress(f"boundary: watching the {problem} rival")
    setting = behaviour(problem)
    grid = [
        (axis, value, run)
        for axis, values in truth.SWEEPS.items()
        for value in values
        for run in range(runs)
    ]
    jobs = [(setting, *point, FIRST_SEED + k) for k, point in enumerate(grid)]
    rows = run_jobs(
        run_point,
        jobs,
        where,
        done=lambda row: progress(
            f"boundary: {row['axis']} {row['value']:+.3f} run {row['run'] + 1}"
        ),
    )
    axes = {}
    for axis, values in truth.SWEEPS.items():
        mine = [r for r in rows if r["axis"] == axis]
        points = [
            (v, [bool(r["label"]) for r in mine if r["value"] == v and r["label"] is not None])
            for v in values
        ]
        judged = [r for r in mine if r["label"] is not None]
        unit = unit_of(truth, axis)
        try:
            fitted: dict[str, Any] = fit_axis(points).to_json(unit)
        except ValueError as e:  # the runs are still worth reporting
            fitted = {"error": str(e)}
        axes[axis] = {
            "unit": unit,
            **fitted,
            "points": [{f"value_{unit}": v, "worked": sum(o), "runs": len(o)} for v, o in points],
            "inconclusive": [
                f"{r['value']:+.3f} run {r['run']}: {r['reason']}"
                for r in mine
                if r["label"] is None
            ],
            "idealised_agrees": sum(r["idealised"] == bool(r["label"]) for r in judged),
            "judged_runs": len(judged),
        }
    judged = [r for r in rows if r["label"] is not None]
    agree = sum(r["idealised"] == bool(r["label"]) for r in judged)
    return {
        "benchmark": "boundary",
        "problem": problem,
        "runs_per_point": runs,
        "axes": axes,
        "runs": rows,
        "peer": {
            "name": truth.IDEALISED,
            "agrees_with_physics": agree,
            "judged_runs": len(judged),
            "agreement_rate": agree / len(judged) if judged else float("nan"),
        },
    }


def render_table(report: dict[str, Any]) -> str:
    lines = [f"boundary of {report['problem']}, {report['runs_per_point']} runs a point"]
    for axis, fit in report["axes"].items():
        unit = fit.get("unit", "m")
        if "error" in fit:
            lines.append(f"{axis:<18} no fit: {fit['error']}")
        else:
            low, high = fit[f"band_{unit}"]
            lines.append(
                f"{axis:<18} boundary {fit[f'boundary_{unit}']:+.3f} {unit}   "
                f"band [{low:+.3f}, {high:+.3f}] {unit}"
                + ("" if fit["monotone"] else "   (runs disagree inside the band)")
            )
        cells = "  ".join(
            f"{p[f'value_{unit}']:+.3f}:{p['worked']}/{p['runs']}" for p in fit["points"]
        )
        lines.append(f"  worked/runs  {cells}")
        for said in fit["inconclusive"]:
            lines.append(f"  inconclusive {said}")
    peer = report["peer"]
    lines.append(
        f"peer, {peer['name']}: agrees with the physics on {peer['agrees_with_physics']} "
        f"of {peer['judged_runs']} runs ({peer['agreement_rate']:.2f})"
    )
    return "\n".join(lines)


def unit_of(truth: Any, axis: str) -> str:
    """The SI unit of a sweep axis (the truth module's ``UNITS``; metres by default)."""
    return str(getattr(truth, "UNITS", {}).get(axis, "m"))


def sweep_size(problem: str) -> int:
    """How many runs the sweep of ``problem`` makes (for the progress bar)."""
    truth = truth_of(problem)
    runs = getattr(truth, "SWEEP_RUNS", RUNS)
    return runs * sum(len(v) for v in getattr(truth, "SWEEPS", {}).values())
