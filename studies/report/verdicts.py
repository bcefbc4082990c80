"""Rows of the 'paper vs flightsim' table and how each verdict is reached."""
import math
from dataclasses import dataclass

from paper_values import RELATIVE_TOLERANCE

HEADER = ["quantity", "paper", "flightsim", "deviation", "verdict"]


@dataclass
class Row:
    quantity: str      # what is compared, with its source in the paper
    paper: str
    flightsim: str
    deviation: str
    verdict: str       # reproduced | differs by X | not flown | case failed: <cause> | no data: <why>
    criterion: str = ""  # how a qualitative outcome was judged (shown under the quantity)

    def cells(self):
        quantity = f"{self.quantity} (judged by: {self.criterion})" if self.criterion else self.quantity
        return [quantity, self.paper, self.flightsim, self.deviation, self.verdict]


def fmt(x, digits=3):
    """A number with `digits` significant digits, no exponent for everyday magnitudes."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "–"
    if x == 0:
        return "0"
    magnitude = math.floor(math.log10(abs(x)))
    decimals = max(0, digits - 1 - magnitude)
    return f"{x:.{decimals}f}"


def blocked(cases):
    """The verdict when any case the row needs did not complete, else ''."""
    for c in cases:
        if not c.flown:
            return f"{c.cause()} ({c.name})"
    return ""


def numeric(quantity, paper, value, unit, cases, note=""):
    """A number compared with the paper's: reproduced within RELATIVE_TOLERANCE of it."""
    unit_text = f" {unit}" if unit else ""
    shown = f"{fmt(value)}{unit_text}" if value is not None and math.isfinite(value) else "–"
    why = blocked(cases)
    if value is not None and math.isfinite(value):
        dev = (value - paper) / abs(paper)
        deviation = f"{round(dev * 100, 1) + 0.0:+.1f} %"  # + 0.0: no "-0.0"
    else:
        dev, deviation = None, "–"
    if why:
        verdict = why
        if dev is not None:
            shown += " (partial run)"
    elif dev is None:
        verdict = f"no data: {note}" if note else "no data"
    elif abs(dev) <= RELATIVE_TOLERANCE:
        verdict = "reproduced"
    else:
        verdict = f"differs by {deviation}"
    return Row(quantity, f"{fmt(paper)}{unit_text}", shown, deviation, verdict)


def qualitative(quantity, paper, measured, passed, criterion, cases, failure=""):
    """An outcome judged by a measurable criterion: passed is True, False or None (no data)."""
    why = blocked(cases)
    if why:
        verdict = why
    elif passed is None:
        verdict = "no data"
    elif passed:
        verdict = "reproduced"
    else:
        verdict = f"differs: {failure}" if failure else "differs: criterion not met"
    return Row(quantity, paper, measured, "criterion met" if passed else ("criterion not met" if passed is False
                                                                         else "–"), verdict, criterion)
