"""Designed experiments: the robot specifies the tool of its next trial, and makes it.

Choosing among the objects at hand (``informative``) can only halve a gap
where some object happens to lie. Where the problem can make objects (its
``MAKEABLE`` ranges: a stick's length and width, a ramp's height and
slope), the robot designs each trial's tool instead, one compared quantity
at a time, by bisection:

* a **quantity** is one made attribute of the tool, taken against the
  attribute of the same name of another object the experiments vary (the
  stick's length less the tube's), else against one it is comparable with
  (a hook's tip, against the tube's width), or on its own where there is
  none;
* its **bracket** runs from the value nearest the boundary that worked (at
  first, the demonstration's) to the value nearest it that failed (at
  first, the far end of what can be made). The failing side is the one the
  demonstration was away from: the rival's stick was longer than the tube,
  so what is unknown is how much shorter it may be;
* the **next trial** is the one :class:`~toolwise.agent.bisection.Quantity`
  chooses: naught first where it lies inside the bracket (boundaries of
  "fits in" and "reaches past" lie near it), then a gallop away from it
  until the outcome changes, then halving; on its own, each end of what can
  be made first. Every other quantity keeps the demonstration's value, so
  that a failure is that quantity's. A quantity may be one the problem makes
  through others (a ramp's slope, through its length at its height:
  :meth:`~toolwise.world.objects.ObjectSpec.with_attributes`);
* a quantity is **settled** when its bracket is narrower than the
  tolerance its attribute was given, or when both ends of what can be made
  worked, the first of them twice (it does not matter: a single success may
  be luck);
* a quantity with naught outside its bracket may fail on both sides (a tip
  too long to pass, one too short to catch): once settled, the other end of
  what can be made is tried, and if that fails, halfway back to the start;
* a **symbolic attribute** the problem can make (a tray's orientation) is
  tried once at each of its other values, first;
* a **pose** relation that held in the demonstration (a hook's tip toward
  the reward) is turned in the first trial and kept in every other
  (:meth:`~toolwise.agent.trials.Trials.instance` draws the instance so);
* a **check** (:meth:`Designer.check`) is a trial where the clause learned
  so far and a settled bisection disagree: the learner asks for one when its
  clause tests an attribute that was not made (a tray's area moves with its
  length), or leaves out one whose bisection saw a failure.

Where the problem can make the members of a group (a tray's loads), two
groups are made from the demonstration's, every member at the least and at
the greatest of what can be made (:func:`made_groups`); a made attribute
comparable with a group fact (the tray's length, with the loads' largest
side) is bracketed against the larger, the hardest case, any other with the
demonstration's group. The other objects (the tube) are taken from those at
hand in turn, so that a margin (``Ls > Lt + 0.08``) is told from a
threshold (``Ls > 0.7``). Nothing here knows what a stick or a tube is:
roles, attribute names and ranges come from the setting and the problem.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping, Sequence

from toolwise.agent.bisection import Quantity
from toolwise.agent.making import Makeable, MakeableSymbols, made_groups, values_of
from toolwise.core.aggregates import group_values
from toolwise.core.errors import InputError
from toolwise.world.objects import ObjectSpec


class Designer:
    """Designs the tool of each trial (see the module docstring).

    Args:
        tool: the demonstration's name of the tool, which is what is made.
        demonstrated: the demonstration's objects of the varied roles, by name.
        roles: each name's role.
        makeable: what the problem can make, by role.
        at_hand: the objects on offer for the other varied roles, by role.
        varied: the attributes each role's objects on offer differ in, by role
            (None: all). Only those are compared with: the rest are the same
            in every trial.
        symbols: the symbolic attributes the problem can make, by role (a
            tray's orientation). Each value other than the demonstration's is
            tried once, first, with everything else as the demonstration had it.
        groups: the roles several of the demonstration's objects share (the
            loads). Where the problem can make their members, two groups are
            made from the demonstration's (:func:`made_groups`): a quantity
            weighed against the group is bracketed with the largest, any
            other with the demonstration's, and the checks take the rest.
        comparable: the facts each made attribute may be taken against where no
            object has one of its name: another's attribute (a hook's tip, against
            a tube's width) or a group's
            (:func:`toolwise.core.aggregates.comparable`).
        posed: whether a pose relation held among the demonstration's objects.
    """

    def __init__(
        self,
        tool: str,
        demonstrated: Mapping[str, ObjectSpec],
        roles: Mapping[str, str],
        makeable: Makeable,
        at_hand: Mapping[str, Sequence[ObjectSpec]],
        varied: Mapping[str, frozenset[str]] | None = None,
        symbols: MakeableSymbols | None = None,
        groups: Collection[str] = (),
        comparable: Mapping[str, Collection[str]] | None = None,
        posed: bool = False,
    ) -> None:
        role = roles[tool]
        if role not in makeable:
            raise InputError(f"the problem cannot make a {role}")
        self.tool = tool
        self.demonstrated = dict(demonstrated)
        self.roles = dict(roles)
        self.others = [n for n in demonstrated if n != tool]
        self.at_hand = {roles[n]: list(at_hand.get(roles[n], ())) for n in self.others}
        self.group_roles = frozenset(groups)
        self.groups: dict[str, list[dict[str, ObjectSpec]]] = {}
        for group in sorted(set(groups) & set(makeable)):
            members = {n: demonstrated[n] for n in self.others if roles[n] == group}
            if members:
                self.groups[group] = [members, *made_groups(members, makeable[group])]
        self.made = 0
        self.pending: dict[str, tuple[Quantity, float, bool]] = {}
        self.quantities: list[Quantity] = []
        # (attribute, the bisections' verdict, the group's turn it was checked with,
        # and whether the rest were near their boundaries or far from them)
        self.checked: list[tuple[str, bool, int | None, str]] = []
        self.check_tools: list[dict[str, float]] = []  # the made attributes of each check
        self.cornered = False  # whether the trial with every quantity near its boundary was made
        self.pose_trial = posed
        self.reaching: set[str] = set()  # the quantities bracketed as far as any other allows
        self.ends: dict[str, list[float]] = {}  # reaching attribute -> made at its other side
        self.end_trials: dict[str, str] = {}  # trial -> the attribute tried at its other side
        self.end_failed: dict[str, bool] = {}  # whether the other end failed
        self.turned: set[str] = set()  # the trials with the demonstration's pose turned
        shown = demonstrated[tool].symbols()
        self.symbol_trials = [
            (attribute, value)
            for attribute, values in (symbols or {}).get(role, {}).items()
            for value in values
            if value != shown.get(attribute)
        ]
        made = values_of(demonstrated[tool])
        for attribute, (least, greatest, tolerance) in makeable[role].items():
            other, against = self._other_with([attribute], varied)
            if other is None:
                across = sorted((comparable or {}).get(attribute, ()))
                other, against = self._other_with(across, varied)
            if other is None:
                other, against = self._group_against(attribute, comparable or {})
            offset = self._value_of(other, against, demonstrated)
            good = made[attribute] - offset
            if other is not None:
                down = good > 0  # the demonstration's tool was the larger: how much less will do?
            else:
                down = good - (least - offset) > (greatest - offset) - good  # toward the far end
            quantity = Quantity(
                attribute, other, least, greatest, tolerance, good, down=down, against=against
            )
            self.quantities.append(quantity)
            low, high = sorted((good, quantity.far_end(offset)))
            if other is not None and other not in self.group_roles and not low < 0 < high:
                self.reaching.add(attribute)  # no boundary near naught to gallop from

    def _other_with(
        self, attributes: Sequence[str], varied: Mapping[str, frozenset[str]] | None
    ) -> tuple[str | None, str]:
        """The first other object, not of a group, with one of ``attributes`` among those
        its role varies in, and that attribute: a made attribute's namesake, or one it
        is comparable with (a hook's tip, with the tube's width). None if there is none."""
        for name in self.others:
            role = self.roles[name]
            if role in self.group_roles:
                continue
            for against in attributes:
                shown = against in values_of(self.demonstrated[name])
                if shown and (varied is None or against in varied.get(role, frozenset())):
                    return name, against
        return None, ""

    def _group_against(
        self, attribute: str, comparable: Mapping[str, Collection[str]]
    ) -> tuple[str | None, str]:
        """The group (role) and its fact that a made ``attribute`` is taken against, if any:
        the first group, and the first of the facts the attribute is comparable with."""
        facts = sorted(comparable.get(attribute, ()))
        if not self.groups or not facts:
            return None, attribute
        return next(iter(self.groups)), facts[0]

    def next(self) -> tuple[str, dict[str, ObjectSpec]] | None:
        """The next trial's objects (demonstration name -> object), or None when settled."""
        if self.pose_trial:
            self.pose_trial = False
            self.made += 1
            self.turned.add(f"m{self.made}")
            # The demonstration's objects as they were: only how they lie differs.
            made = self.demonstrated[self.tool].with_attributes(f"made{self.made}")
            return f"m{self.made}", {self.tool: made, **self._shown()}
        if self.symbol_trials:
            attribute, symbol = self.symbol_trials.pop(0)
            self.made += 1
            base = self.demonstrated[self.tool].with_attributes(f"made{self.made}")
            made = base.with_symbols(**{attribute: symbol})
            return f"m{self.made}", {self.tool: made, **self._others(0)}
        for quantity in self.quantities:
            offset = self._reach(quantity)
            if quantity.settled(offset):
                continue
            value = quantity.next_value(offset)
            far = quantity.bad is None and abs(value - quantity.far_end(offset)) < 1e-9
            self.made += 1
            ident = f"m{self.made}"
            tool, others = self._design(quantity, value)
            # What was made, within what can be: the value the trial really tries.
            tried = values_of(tool)[quantity.attribute] - self._offset(quantity, others)
            self.pending[ident] = (quantity, tried, far)
            return ident, {self.tool: tool, **others}
        return self._other_end()

    def _other_end(self) -> tuple[str, dict[str, ObjectSpec]] | None:
        """For a settled quantity that reaches (:attr:`reaching`), whose failures may
        lie on both sides of the demonstration's value: the tool with it at the other
        end of what can be made, the rest as demonstrated; where that failed, once
        more halfway back (a failure alone lets a clause draw its line anywhere up
        to the demonstration's value)."""
        demonstrated = values_of(self.demonstrated[self.tool])
        for quantity in self.quantities:
            attribute, tried = quantity.attribute, self.ends.get(quantity.attribute, [])
            if attribute not in self.reaching or len(tried) > 1:
                continue
            if not tried:
                value = quantity.greatest if quantity.down else quantity.least
                if abs(value - demonstrated[attribute]) <= quantity.tolerance:
                    continue
            elif self.end_failed.get(attribute):
                value = (tried[0] + demonstrated[attribute]) / 2
            else:
                continue
            self.ends[attribute] = [*tried, value]
            self.made += 1
            ident, shown = f"m{self.made}", self._shown()
            self.end_trials[ident] = attribute
            tool, _ = self._made(quantity, value - self._offset(quantity, shown), shown)
            return ident, {self.tool: tool, **shown}
        return None

    def check(
        self, predicts: Callable[[dict[str, ObjectSpec]], bool]
    ) -> tuple[str, dict[str, ObjectSpec]] | None:
        """A trial where the learned clause and a settled bisection disagree, or None.

        Each bisection found, with everything else as the demonstration had
        it, a value of its quantity that worked and one that failed. The
        clause may have drawn the line with another attribute, one that moved
        with the quantity in every trial (a tray's area, with its length). So
        for each settled quantity three tools are considered (the unsettled
        quantities as demonstrated). One has the quantity at its failing value
        and every other settled quantity at the end of what can be made on
        its working side (against an object, the demonstration's value: past
        it nothing was tried): the bisections say it fails. Another has every
        settled quantity at the value nearest its boundary that worked, and
        the last the quantity there with the others at those far ends: the
        bisections say both work (the last refutes a clause that bounds an
        unmade attribute from above). The first that the clause
        (``predicts``) says the opposite of is tried. A clause that bounds the
        made quantities themselves agrees with the bisections, and nothing is
        tried. A quantity bracketed against a group is checked with the other
        groups, and the trial that tells a margin from a bound on the tool
        alone is made whatever the clause says (:meth:`_tells_margin`). A
        check that cannot be made as asked is not made (:meth:`_cut`).
        """
        settled = [q for q in self.quantities if q.settled(self._reach(q))]
        corner = self._corner(settled)
        if corner is not None:
            return corner
        for quantity in settled:
            if quantity.bad is None:
                continue
            rest = [q for q in self.quantities if q is not quantity]
            for turn, others in self._check_others(quantity):
                far = self._set(rest, settled, others, near=False)
                near = self._set(rest, settled, others, near=True)
                checks = (
                    (quantity.bad, far, False, "far"),
                    (quantity.good, near, True, "near"),
                    (quantity.good, far, True, "far"),
                )
                for value, fields, works, side in checks:
                    key = (quantity.attribute, works, turn, side)
                    if key in self.checked:
                        continue
                    made = {**fields, quantity.attribute: self._within(quantity, value, others)}
                    wanted = self._set(rest, settled, others, side == "near", clamp=False)
                    wanted[quantity.attribute] = value + self._offset(quantity, others)
                    if made in self.check_tools or self._cut(made, wanted):
                        continue  # every quantity at its working value again, or not makeable
                    name = f"made{self.made + 1}"
                    tool = self.demonstrated[self.tool].with_attributes(name, **made)
                    telling = side == "near" and works and self._tells_margin(quantity, turn)
                    if telling or predicts({self.tool: tool, **others}) != works:
                        self.checked.append(key)
                        return self._checking(made, tool, others)
        return None

    def _checking(
        self, made: dict[str, float], tool: ObjectSpec, others: dict[str, ObjectSpec]
    ) -> tuple[str, dict[str, ObjectSpec]]:
        """A check trial of ``tool`` with ``others``, its made attributes ``made`` kept
        so that the same check is not made twice."""
        self.check_tools.append(made)
        self.made += 1
        return f"m{self.made}", {self.tool: tool, **others}

    def _tells_margin(self, quantity: Quantity, turn: int | None) -> bool:
        """Whether the working value of a quantity bracketed against a group, with the
        group of ``turn``, tells a margin from a bound on the tool alone: so when
        the bracket is narrower than the two groups differ. There the margin says
        the tool works and every bound the bracket allows says it fails, whatever
        the clause so far, so the trial is made."""
        group = self.groups.get(quantity.other or "")
        if group is None or turn is None or quantity.bad is None:
            return False
        hardest, this = (self._offset(quantity, g) for g in (group[-1], group[turn]))
        return abs(quantity.good - quantity.bad) < abs(hardest - this)

    def _corner(self, settled: list[Quantity]) -> tuple[str, dict[str, ObjectSpec]] | None:
        """Once, where two or more quantities have been bracketed: the tool with every
        one at the value nearest its boundary that worked, at once, with the groups
        they were bracketed against. Each bracket was found with the others as
        demonstrated; whether they hold together (a narrow tray that is also short)
        only this trial says, whatever the clause so far."""
        bracketed = [q for q in settled if q.bad is not None]
        if len(bracketed) < 2 or self.cornered:
            return None
        others = self._others(self.made + 1, -1)  # each group at its hardest
        made = self._set(self.quantities, settled, others, near=True)
        self.cornered = True
        if made in self.check_tools:
            return None
        tool = self.demonstrated[self.tool].with_attributes(f"made{self.made + 1}", **made)
        return self._checking(made, tool, others)

    def _check_others(self, quantity: Quantity) -> list[tuple[int | None, dict[str, ObjectSpec]]]:
        """The other objects a settled quantity is checked with: for one bracketed
        against a group, each other group (the smallest first), since a clause
        that bounds the tool alone and one that weighs it against the group
        disagree there; else the next of those at hand."""
        group = self.groups.get(quantity.other or "")
        if group is None:
            return [(None, self._others(self.made + 1))]
        turns = [t for t in reversed(range(len(group))) if t != len(group) - 1]
        return [(t, self._others(self.made + 1, t)) for t in turns]

    @property
    def bracketed(self) -> list[str]:
        """The made attributes whose bisection has seen a failure: they matter."""
        return [q.attribute for q in self.quantities if q.bad is not None]

    @property
    def weighs_groups(self) -> bool:
        """Whether some quantity is bracketed against a group (its checks are worth asking)."""
        return any(q.other in self.groups for q in self.quantities)

    def _set(
        self,
        rest: list[Quantity],
        settled: list[Quantity],
        others: Mapping[str, ObjectSpec],
        near: bool,
        clamp: bool = True,
    ) -> dict[str, float]:
        """The attributes of ``rest``: settled ones at the value nearest their boundary
        that worked (``near``) or at the end of what can be made on their working
        side; the others as demonstrated. Within what can be made, if ``clamp``."""
        out = {}
        for q in rest:
            if not any(q is done for done in settled):
                out[q.attribute] = self._within(q, q.start, others, clamp)
            elif near:
                out[q.attribute] = self._within(q, q.good, others, clamp)
            elif q.other is not None and q.other not in self.groups:
                # Nothing was tried past it: a tip too short may fail to catch.
                out[q.attribute] = self._within(q, q.start, others, clamp)
            else:
                out[q.attribute] = q.least if q.down is False else q.greatest
        return out

    def _within(
        self, quantity: Quantity, value: float, others: Mapping[str, ObjectSpec], clamp: bool = True
    ) -> float:
        """The attribute's value that puts ``quantity`` at ``value`` with ``others``,
        within what can be made (if ``clamp``)."""
        made = value + self._offset(quantity, others)
        return round(min(max(made, quantity.least), quantity.greatest) if clamp else made, 4)

    def _cut(self, made: Mapping[str, float], wanted: Mapping[str, float]) -> bool:
        """Whether a made attribute is more than its tolerance off what was wanted: the
        tool cannot be made as asked, and would try something else (a tip too short)."""
        return any(
            abs(made[q.attribute] - wanted[q.attribute]) > q.tolerance for q in self.quantities
        )

    def tell(self, ident: str, label: int | None) -> None:
        """What trial ``ident`` gave: 1 worked, 0 failed, None said nothing."""
        if ident in self.end_trials:
            self.end_failed.setdefault(self.end_trials.pop(ident), label == 0)
            return
        if ident not in self.pending:
            return  # a symbol's or a check's trial: its outcome is the learner's alone
        quantity, value, far = self.pending.pop(ident)
        if label is None:
            # Said nothing: the next trial designs it again, but not at the end of what
            # can be made (a stick too wide to grip tells nothing however often it is made).
            quantity.far_said_nothing = quantity.far_said_nothing or far
            return
        quantity.tell(value, bool(label), far)

    def _design(self, varied: Quantity, value: float) -> tuple[ObjectSpec, dict[str, ObjectSpec]]:
        """The tool with ``varied`` at ``value``, every other quantity at the
        demonstration's, and the other objects for it: the next of those at hand,
        in turn, with which that tool can be made (else the demonstration's own)."""
        # A quantity weighed against a group is bracketed with the group made at its
        # largest, the hardest of them: the margin found there holds for the rest. Any
        # other is bracketed with the demonstration's group, so that a failure is its own.
        group = -1 if varied.other in self.groups else 0
        turns = range(self.made, self.made + self._turns())
        choices = [self._others(k, group) for k in turns]
        for others in [*choices, self._shown()]:
            tool, clamped = self._made(varied, value, others)
            if not clamped:
                return tool, others
        return tool, others

    def _shown(self) -> dict[str, ObjectSpec]:
        """The demonstration's own other objects."""
        return {n: self.demonstrated[n] for n in self.others}

    def _turns(self) -> int:
        return max((len(v) for v in self.at_hand.values()), default=0) or 1

    def _others(self, turn: int, group_turn: int | None = None) -> dict[str, ObjectSpec]:
        """The other objects of turn ``turn``: those at hand in turn, by role, and each
        group's turn (``group_turn``, else ``turn``) of the demonstration's and the
        made ones."""
        out = {}
        for name in self.others:
            group = self.groups.get(self.roles[name])
            if group is not None:
                k = turn if group_turn is None else group_turn
                out[name] = group[k % len(group)][name]
                continue
            offered = self.at_hand.get(self.roles[name]) or [self.demonstrated[name]]
            out[name] = offered[turn % len(offered)]
        return out

    def _reach(self, quantity: Quantity) -> float:
        """What the quantity's bracket is against: the demonstration's object, or where
        naught lay outside it (:attr:`reaching`) the one at hand that lets the tool go
        farthest (the longest tip fits any wide tube; in the narrowest it may not)."""
        shown = self._offset(quantity, self.demonstrated)
        if quantity.attribute not in self.reaching or quantity.other is None:
            return shown
        offered = self.at_hand.get(self.roles[quantity.other]) or []
        offsets = [shown, *(values_of(o).get(quantity.against, shown) for o in offered)]
        return max(offsets) if quantity.down else min(offsets)

    def _offset(self, quantity: Quantity, objects: Mapping[str, ObjectSpec]) -> float:
        return self._value_of(quantity.other, quantity.against, objects)

    def _value_of(
        self, other: str | None, attribute: str, objects: Mapping[str, ObjectSpec]
    ) -> float:
        """What a quantity is against among ``objects``: ``attribute`` of the object
        ``other``, or the group fact of the group (role) ``other``; naught alone."""
        if other is None:
            return 0.0
        if other in self.groups:
            members = [s for n, s in objects.items() if self.roles.get(n) == other]
            return group_values([(m.length, m.width) for m in members])[attribute]
        return values_of(objects[other]).get(attribute, 0.0)

    def _made(
        self, varied: Quantity, value: float, others: Mapping[str, ObjectSpec]
    ) -> tuple[ObjectSpec, bool]:
        """The tool with ``varied`` at ``value`` and every other quantity at the
        demonstration's, within what can be made; and whether it had to be cut to fit."""
        base = self.demonstrated[self.tool]
        fields: dict[str, float] = {}
        clamped = False
        for quantity in self.quantities:
            if quantity is varied:
                margin = value
            else:
                margin = values_of(base)[quantity.attribute] - self._offset(
                    quantity, self.demonstrated
                )
            wanted = margin + self._offset(quantity, others)
            made = min(max(wanted, quantity.least), quantity.greatest)
            clamped = clamped or abs(made - wanted) > 1e-9
            fields[quantity.attribute] = round(made, 4)
        return base.with_attributes(f"made{self.made}", **fields), clamped
