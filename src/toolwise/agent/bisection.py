"""One quantity of a designed experiment, and its bracket: where success turns to failure.

A quantity is one made attribute of the tool, against an attribute of
another object or a fact of a group (or alone). Its bracket runs from the
value nearest the boundary that worked to the value nearest it that failed,
and each trial's outcome narrows it; :class:`Quantity` says which value to
try next. The designer (:mod:`toolwise.agent.design`) keeps one per made
attribute and makes the tool that tries it.

Against another object, the first trial is at naught, where the tool equals
the other object, when naught lies inside the bracket: boundaries of "fits
in" and "reaches past" lie near it. From there the trials gallop away, the
step doubling from the quantity's tolerance, until the outcome changes,
and try the end of what can be made where the gallop would pass it; then
they halve the bracket. Where naught worked (a ramp level with the platform
climbs as well as the rival's, just below it), the far end is tried first:
if it works too, the failures lie the other way, and the search turns
round. On its own, a quantity is tried first at the end of what can be
made on the side with more room, and when that works, at the other end;
the bracket is halved from there. Where both ends worked, the first is
tried once more before the quantity is taken not to matter.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class Quantity:
    """One made attribute of the tool, against ``against`` of ``other`` (if any)."""

    attribute: str
    other: str | None  # the demonstration name of the object (or the group role) it is against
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
    end_worked: bool = False  # and the other end worked too, and the first again
    recheck: bool = False  # both ends worked once: the first is tried again
    far_said_nothing: bool = False  # a trial at the end of what can be made told nothing
    against: str = ""  # the other's attribute it is against (default: ``attribute``)
    start: float = field(init=False)  # the demonstration's value

    def __post_init__(self) -> None:
        self.start = self.good
        self.against = self.against or self.attribute

    def far_end(self, offset: float) -> float:
        """The end of what can be made on the failing side, as a value of the quantity."""
        return (self.least if self.down else self.greatest) - offset

    def first_end(self, offset: float) -> float:
        """The end of what can be made that was tried first, once the search turned round."""
        return (self.greatest if self.down else self.least) - offset

    def settled(self, offset: float) -> bool:
        if self.recheck:
            return False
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
        if self.recheck:
            return self.first_end(offset)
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
        if self.recheck:
            self._rechecked(value, worked)
            return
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
                # Both ends worked. The first may have worked by luck, or only with the
                # objects it was tried with: it is tried again, in a fresh instance,
                # before the quantity is taken not to matter.
                self.recheck = True
            else:  # one end of what can be made worked: the failures may lie the other way
                self.looked_back, self.down, self.good = True, not self.down, self.start
                self.gallop, self.flipped = 0, False

    def _rechecked(self, value: float, worked: bool) -> None:
        """How the first end went when tried again: if it worked, the quantity does not
        matter; if not, the failures lie that way after all, beyond the value nearest
        it that worked (the demonstration's, or naught's where naught worked)."""
        self.recheck = False
        if worked:
            self.end_worked = True
            return
        working = [self.start, *([0.0] if self.zero else [])]
        self.down = value < self.start
        self.good, self.bad = (min(working) if self.down else max(working)), value
        self.gallop, self.flipped = 0, False


def _naught(value: float) -> bool:
    """Whether a made value is naught (the tool as large as the other object), to rounding."""
    return abs(value) < 1e-6
