"""How the robot uses a tool: the one dispatch on how it is used.

Held, a tool moves an object (with the tool primitives known for the
shapes, learned on the way where there are none); moved, the robot pushes
it with its fingers; as a support, the robot drives over it; carrying, it
loads it and takes it by its handle. Experiments
(:mod:`toolwise.agent.trials`), ``attempt`` and ``solve`` all go through
:func:`use_tool`.
"""

from __future__ import annotations

from typing import Any

from toolwise.core.logic import Literal
from toolwise.core.usage import ToolUse
from toolwise.executor.behaviours import Context
from toolwise.manipulation.attempt import AttemptResult, attempt
from toolwise.manipulation.carrying import attempt_carry
from toolwise.manipulation.crossing import attempt_cross
from toolwise.manipulation.knowledge import find_primitives, with_primitives
from toolwise.motion.tools import ToolPrimitive


def use_tool(
    ctx: Context,
    primitives: list[dict[str, Any]],
    use: ToolUse,
    tool: str,
    obj: str,
    effects: tuple[Literal, ...],
    seed: int,
) -> AttemptResult[Any]:
    """Attempt ``effects`` with ``tool`` on ``obj``, used in the way ``use`` says.

    Held, the tool moves the object; moved (``obj`` is the tool), the robot
    pushes it with its fingers; as a support, the robot drives over it toward
    ``obj``; carrying, the robot loads it with what the effects are about
    and takes it by its handle where they should go. Tool primitives come
    from (and are added to) ``primitives``, as for :func:`attempt_with`.
    This is the one dispatch on how a tool is used: experiments,
    ``attempt`` and ``solve`` all go through it.
    """
    if use is ToolUse.SUPPORT:
        return attempt_cross(ctx, tool, obj, effects)
    if use is ToolUse.CARRIES:
        # What rides on a carrier depends on where it lies: measured afresh each time.
        return attempt_carry(ctx, tool, effects, seed=seed, load=True)
    return attempt_with(ctx, primitives, tool, obj, effects, seed)


def attempt_with(
    ctx: Context,
    primitives: list[dict[str, Any]],
    tool: str,
    obj: str,
    effects: tuple[Literal, ...],
    seed: int,
) -> AttemptResult[ToolPrimitive]:
    """Attempt with the tool primitives known for these shapes among ``primitives``;
    when there are none the attempt learns them, and they are added (in place)."""
    tool_spec, obj_spec = ctx.scene.object(tool), ctx.scene.object(obj)
    known = find_primitives(primitives, tool_spec, obj_spec)
    result = attempt(ctx, tool, obj, effects, known, seed=seed)
    if known is None and result.primitives:
        primitives[:] = with_primitives(primitives, tool_spec, obj_spec, result.primitives)
    return result
