"""Designed experiments: the robot specifies the tool of its next trial, and makes it.

Choosing among the objects at hand (``informative``) can only halve a gap
where some object happens to lie. Where the problem can make objects (its
``MAKEABLE`` ranges: a stick's length and width, a ramp's height and
slope), the robot designs each trial's tool instead, one compared quantity
at a time, by bisection:

* a **quantity** is one made attribute of the tool, taken against the
  attribute of the same name of another object the experiments vary (the
  stick's length less the tube's), or on its own where there is none;
* its **bracket** runs from the value nearest the boundary that worked (at
  first, the demonstration's) to the value nearest it that failed (at
  first, the far end of what can be made). The failing side is the one the
  demonstration was away from: the rival's stick was longer than the tube,
  so what is unknown is how much shorter it may be;
* the **next trial** sets that quantity to naught first, where the tool
  equals the other object (when naught lies inside the bracket). Boundaries
  of "fits in" and "reaches past" lie near naught, so from there the trials
  gallop away from it, the step doubling from the quantity's tolerance,
  until the outcome changes, and try the end of what can be made where the
  gallop would pass it; then they halve the bracket. Where naught worked
  (the rival's ramp stood just below the platform, and one level with it
  climbs as well), the far end is tried first: if it works too, the
  failures lie the other way, and the search turns round. Without another
  object to compare with, the first trial is the end of what can be made
  on the side with more room, and when that works, the other end; the
  bracket is halved from there. Every other quantity keeps the
  demonstration's value, so that a failure is that quantity's. A quantity
  may be one the problem makes through others (a ramp's slope, through its
  length at its height: :meth:`~toolwise.world.objects.ObjectSpec.with_attributes`);
* a quantity is **settled** when its bracket is narrower than the
  tolerance its attribute was given, or when the far end of what can be
  made worked (it does not matter);
* a **symbolic attribute** the problem can make (a tray's orientation) is
  tried once at each of its other values, first;
* a **check** (:meth:`Designer.check`) is a trial where the clause learned
  so far and a settled bisection disagree: the learner asks for one when
  its clause tests an attribute that was not made (a tray's area moves with
  its length, and can draw the same line on these trials).

The other objects (the tube) are taken from those at hand in turn, one
trial after another. Trials with tubes of different sizes tell a margin
(``Ls > Lt + 0.08``) from a threshold (``Ls > 0.7``), so that every
comparison the clause could use is checked. Nothing here knows what a
stick or a tube is: roles, attribute names and ranges come from the
setting and the problem.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

from toolwise.core.errors import InputError
from toolwise.world.objects import ObjectSpec

# role -> attribute -> (least, greatest, tolerance), in metres
Makeable = Mapping[str, Mapping[str, tuple[float, float, float]]]
# role -> symbolic attribute -> the values it can be made in
MakeableSymbols = Mapping[str, Mapping[str, tuple[str, ...]]]


@dataclass
class Quantity:
    """One made attribute of the tool, against the same attribute of ``other`` (if any)."""

    attribute: str
    other: str | None  # the demonstration name of the object it is compared with
    least: float
    greatest: float
    tolerance: float
    good: float  # the value nearest the boundary that worked
    bad: float | None = None  # the value nearest it that failed
    down: bool = True  # failures lie below ``good``
    tried: list[float] = field(default_factory=list)
    zero: bool | None = None  # how the trial at naught went, once made
    gallop: int = 0  # trials since naught that went as naught did
    flipped: bool = False  # a trial since naught went the other way
    looked_back: bool = False  # an end of what can be made worked: it looks the other way
    end_worked: bool = False  # and the other end worked too
    far_said_nothing: bool = False  # a trial at the end of what can be made told nothing
    start: float = field(init=False)  # the demonstration's value

    def __post_init__(self) -> None:
        self.start = self.good

    def far_end(self, offset: float) -> float:
        """The end of what can be made on the failing side, as a value of the quantity."""
        return (self.least if self.down else self.greatest) - offset

    def settled(self, offset: float) -> bool:
        if self.bad is None and self.end_worked:
            return True
        if self.other is None and self.bad is None and not self.far_said_nothing:
            # Alone, an end of what can be made is tried before it is taken to fail,
            # however near it lies (a demonstrated rim of 1 cm, a rimless tray).
            return False
        end = self.far_end(offset)
        bad = end if self.bad is None else self.bad  # when the far end is near, it does not matter
        return abs(self.good - bad) <= self.tolerance * (1 + 1e-6)

    def next_value(self, offset: float) -> float:
        bad = self.far_end(offset) if self.bad is None else self.bad
        if (
            self.bad is None
            and not self.far_said_nothing
            and (self.other is None or (self.zero and not self.looked_back))
        ):
            # Alone, or where naught worked: the end of what can be made first. It may
            # not matter; or the failures may lie the other way (then, alone, that end
            # next; against another object, a gallop from the demonstration's value).
            return bad
        low, high = sorted((self.good, bad))
        if self.other is not None and low < 0.0 < high and not any(map(_naught, self.tried)):
            return 0.0
        if self.zero is not None and not self.flipped:
            # Gallop away from naught, doubling the step, until the outcome changes.
            start, toward = (self.good, bad) if self.zero else (bad, self.good)
            step = self.tolerance * float(2**self.gallop)
            value = start + step if toward > start else start - step
            if abs(toward - value) > self.tolerance / 2 and (value - start) * (toward - value) > 0:
                return value
            if self.bad is None:
                return toward  # the gallop would pass the end of what can be made: try the end
        return (self.good + bad) / 2

    def tell(self, value: float, worked: bool, far: bool = False) -> None:
        """How the trial at ``value`` went; ``far``: it was the end of what can be made."""
        self.tried.append(value)
        if self.other is not None and _naught(value):
            self.zero = worked
        elif self.zero is not None and not self.flipped and not far:
            if worked == self.zero:
                self.gallop += 1
            else:
                self.flipped = True
        nearer = (value < self.good) if self.down else (value > self.good)
        if worked and nearer:
            self.good = value
        elif not worked and (
            self.bad is None or abs(value - self.good) < abs(self.bad - self.good)
        ):
            self.bad = value
        if far and worked and self.bad is None:
            if self.looked_back:
                self.end_worked = True  # both ends worked: it does not matter
            else:  # one end of what can be made worked: the failures may lie the other way
                self.looked_back, self.down, self.good = True, not self.down, self.start
                self.gallop, self.flipped = 0, False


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
    ) -> None:
        role = roles[tool]
        if role not in makeable:
            raise InputError(f"the problem cannot make a {role}")
        self.tool = tool
        self.demonstrated = dict(demonstrated)
        self.roles = dict(roles)
        self.others = [n for n in demonstrated if n != tool]
        self.at_hand = {roles[n]: list(at_hand.get(roles[n], ())) for n in self.others}
        self.made = 0
        self.pending: dict[str, tuple[Quantity, float, bool]] = {}
        self.quantities: list[Quantity] = []
        self.checked: list[tuple[str, bool]] = []  # (attribute, the bisections' verdict)
        self.check_tools: list[dict[str, float]] = []  # the made attributes of each check
        shown = demonstrated[tool].symbols()
        self.symbol_trials = [
            (attribute, value)
            for attribute, values in (symbols or {}).get(role, {}).items()
            for value in values
            if value != shown.get(attribute)
        ]
        made = _values(demonstrated[tool])
        for attribute, (least, greatest, tolerance) in makeable[role].items():
            other = next(
                (
                    n
                    for n in self.others
                    if attribute in _values(demonstrated[n])
                    and (varied is None or attribute in varied.get(roles[n], frozenset()))
                ),
                None,
            )
            offset = _values(demonstrated[other])[attribute] if other is not None else 0.0
            good = made[attribute] - offset
            if other is not None:
                down = good > 0  # the demonstration's tool was the larger: how much less will do?
            else:
                down = good - (least - offset) > (greatest - offset) - good  # toward the far end
            self.quantities.append(
                Quantity(attribute, other, least, greatest, tolerance, good, down=down)
            )

    def next(self) -> tuple[str, dict[str, ObjectSpec]] | None:
        """The next trial's objects (demonstration name -> object), or None when settled."""
        if self.symbol_trials:
            attribute, symbol = self.symbol_trials.pop(0)
            self.made += 1
            base = self.demonstrated[self.tool].with_attributes(f"made{self.made}")
            made = base.with_symbols(**{attribute: symbol})
            return f"m{self.made}", {self.tool: made, **self._others(0)}
        for quantity in self.quantities:
            offset = self._offset(quantity, self.demonstrated)
            if quantity.settled(offset):
                continue
            value = quantity.next_value(offset)
            far = quantity.bad is None and abs(value - quantity.far_end(offset)) < 1e-9
            self.made += 1
            ident = f"m{self.made}"
            tool, others = self._design(quantity, value)
            # What was made, within what can be: the value the trial really tries.
            tried = _values(tool)[quantity.attribute] - self._offset(quantity, others)
            self.pending[ident] = (quantity, tried, far)
            return ident, {self.tool: tool, **others}
        return None

    def check(
        self, predicts: Callable[[dict[str, ObjectSpec]], bool]
    ) -> tuple[str, dict[str, ObjectSpec]] | None:
        """A trial where the learned clause and a settled bisection disagree, or None.

        Each bisection found, with everything else as the demonstration had
        it, a value of its quantity that worked and one that failed. The
        clause may have drawn the line with another attribute, one that moved
        with the quantity in every trial (a tray's area, with its length). So
        for each settled quantity two tools are considered (the unsettled
        quantities as demonstrated). One has the quantity at its failing value
        and every other settled quantity at the end of what can be made on
        its working side: the bisections say it fails. The other has every
        settled quantity at the value nearest its boundary that worked: the
        bisections say it works. The first that the clause (``predicts``) says
        the opposite of is tried. A clause that bounds the made quantities
        themselves agrees with the bisections, and nothing is tried.
        """
        settled = [q for q in self.quantities if q.settled(self._offset(q, self.demonstrated))]
        for quantity in settled:
            if quantity.bad is None:
                continue
            others = self._others(self.made + 1)
            rest = [q for q in self.quantities if q is not quantity]
            far = self._set(rest, settled, others, near=False)
            near = self._set(rest, settled, others, near=True)
            checks = ((quantity.bad, far, False), (quantity.good, near, True))
            for value, fields, works in checks:
                key = (quantity.attribute, works)
                if key in self.checked:
                    continue
                made = {**fields, quantity.attribute: self._within(quantity, value, others)}
                if made in self.check_tools:  # every quantity at its working value, again
                    continue
                tool = self.demonstrated[self.tool].with_attributes(f"made{self.made + 1}", **made)
                if predicts({self.tool: tool, **others}) != works:
                    self.checked.append(key)
                    self.check_tools.append(made)
                    self.made += 1
                    return f"m{self.made}", {self.tool: tool, **others}
        return None

    def _set(
        self,
        rest: list[Quantity],
        settled: list[Quantity],
        others: Mapping[str, ObjectSpec],
        near: bool,
    ) -> dict[str, float]:
        """The attributes of ``rest``: settled ones at the value nearest their boundary
        that worked (``near``) or at the end of what can be made on their working
        side; the others as demonstrated."""
        out = {}
        for q in rest:
            if not any(q is done for done in settled):
                out[q.attribute] = self._within(q, q.start, others)
            elif near:
                out[q.attribute] = self._within(q, q.good, others)
            else:
                out[q.attribute] = q.least if q.down is False else q.greatest
        return out

    def _within(self, quantity: Quantity, value: float, others: Mapping[str, ObjectSpec]) -> float:
        """The attribute's value that puts ``quantity`` at ``value`` with ``others``,
        within what can be made."""
        made = value + self._offset(quantity, others)
        return round(min(max(made, quantity.least), quantity.greatest), 4)

    def tell(self, ident: str, label: int | None) -> None:
        """What trial ``ident`` gave: 1 worked, 0 failed, None said nothing."""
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
        choices = [self._others(k) for k in range(self.made, self.made + self._turns())]
        for others in [*choices, dict((n, self.demonstrated[n]) for n in self.others)]:
            tool, clamped = self._made(varied, value, others)
            if not clamped:
                return tool, others
        return tool, others

    def _turns(self) -> int:
        return max((len(v) for v in self.at_hand.values()), default=0) or 1

    def _others(self, turn: int) -> dict[str, ObjectSpec]:
        """The other objects of turn ``turn``: those at hand in turn, by role."""
        out = {}
        for name in self.others:
            offered = self.at_hand.get(self.roles[name]) or [self.demonstrated[name]]
            out[name] = offered[turn % len(offered)]
        return out

    def _offset(self, quantity: Quantity, objects: Mapping[str, ObjectSpec]) -> float:
        if quantity.other is None:
            return 0.0
        return _values(objects[quantity.other]).get(quantity.attribute, 0.0)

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
                margin = _values(base)[quantity.attribute] - self._offset(
                    quantity, self.demonstrated
                )
            wanted = margin + self._offset(quantity, others)
            made = min(max(wanted, quantity.least), quantity.greatest)
            clamped = clamped or abs(made - wanted) > 1e-9
            fields[quantity.attribute] = round(made, 4)
        return base.with_attributes(f"made{self.made}", **fields), clamped


def _naught(value: float) -> bool:
    """Whether a made value is naught (the tool as large as the other object), to rounding."""
    return abs(value) < 1e-6


def _values(spec: ObjectSpec) -> dict[str, float]:
    return {k: float(v) for k, v in spec.attributes().items()}
