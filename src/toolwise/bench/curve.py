"""The learning curve: how right each theory of a lesson is, graded by the measured truth.

For grading only: ``toolwise learn`` reports it, and ``toolwise bench
designed`` compares strategies by it. It reads a problem's truth module,
which the learning path never imports.
"""

from __future__ import annotations

from typing import Any

HELD_OUT = 200  # candidates the learning curve is graded on
HELD_OUT_POOLS = range(7_777, 7_777 + 8)  # the pools they are drawn from


def held_out_curve(lesson: Any) -> list[float]:
    """Accuracy of the last behaviour's theory after each experiment, on held-out candidates.

    The candidates are combinations of objects from pools the robot never
    experimented with, graded by the problem's measured truth (its
    ``truth.judge``), which the learner never sees. A candidate inside the
    truth's band is left out: neither answer would be wrong. Where the truth
    grades only whole instances (the hook's facing), there is no curve.
    """
    import numpy as np

    from toolwise.agent.trials import candidate, combinations, varied_attributes
    from toolwise.core.errors import InputError
    from toolwise.problems import experiment_pool, truth_of

    part = lesson.parts[-1] if lesson.parts else None
    try:
        truth = truth_of(lesson.problem)
    except InputError:  # a problem with no truth to grade by
        return []
    if part is None or part.campaign is None or part.trials is None or not hasattr(truth, "judge"):
        return []
    setting = part.setting
    pools = [experiment_pool(lesson.problem, seed) for seed in HELD_OUT_POOLS]
    pool = {role: [o for p in pools for o in p[role]] for role in pools[0]}
    varied = varied_attributes(part.trials.pool)  # described as the learner's own were
    everything = combinations(setting, pool)
    picked = np.random.default_rng(7_777).permutation(len(everything))[: 4 * HELD_OUT]
    held, labels = [], []
    for k in picked:
        ident, chosen = everything[int(k)]
        by_role: dict[str, Any] = {}
        for name, spec in chosen.items():
            role = setting.roles[name]
            by_role[role] = (*by_role.get(role, ()), spec) if role in setting.groups else spec
        said = truth.judge(by_role)
        if said is not None:
            held.append(candidate(setting, ident, chosen, varied))
            labels.append(int(said))
        if len(held) == HELD_OUT:
            break
    if not held:  # the truth says nothing of objects alone (a hook's facing is the instance's)
        return []
    curve = []
    for theory in part.campaign.theories:
        right = sum(
            int(theory.covers(c.example(0))) == y for c, y in zip(held, labels, strict=True)
        )
        curve.append(right / len(held))
    return curve
