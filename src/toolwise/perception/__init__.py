"""The perception box: abstract predicates computed from primitive state.

Predicates are registered in one place (:mod:`.predicates`); each is a
function of the scene's object specs and the primitive state, with the
thresholds it uses kept beside it. :func:`.abstract.abstract_state` turns a
primitive state into the :class:`~toolwise.core.state.AbstractState` that
the planner, the Observer and the Generaliser work on.
"""
