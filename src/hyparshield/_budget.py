"""The machine's memory as a budget: a command that sizes its work by an input checks its estimate first.

Every command whose memory grows with an input (the SPH tank's and the flume's particles, the FEM mesh, the
uplift grid, the surge record's bootstrap) estimates the bytes it will need from the input alone and calls
:func:`check_memory` before it allocates anything large. The budget is the memory the machine has available
now (``MemAvailable`` in /proc/meminfo, less a margin for the rest of the process), or
``HYPARSHIELD_MEMORY_BUDGET`` when it is set (bytes, or a number with K, M, G or T: "8G"), so that a user can
lower it for a shared machine or raise it where the estimate is too careful.
"""

from __future__ import annotations

import os
import re

from hyparshield.errors import InputError

#: the environment variable that overrides the budget
BUDGET_ENV = "HYPARSHIELD_MEMORY_BUDGET"
#: the share of the available memory a command may plan to use (the rest: the interpreter, the libraries)
AVAILABLE_SHARE = 0.8
_UNITS = {"": 1, "K": 1024, "M": 1024**2, "G": 1024**3, "T": 1024**4}


def parse_bytes(text: str) -> float:
    """"8G", "512M", "1.5e9" → bytes; raises ``ValueError`` naming the budget variable."""
    m = re.fullmatch(r"\s*([0-9]*\.?[0-9]+(?:[eE][+-]?[0-9]+)?)\s*([KMGT]?)i?B?\s*", str(text), re.IGNORECASE)
    if not m or float(m.group(1)) <= 0:
        raise InputError(f"{BUDGET_ENV} = {text!r}: give the memory budget in bytes or with K, M, G or T "
                         "(e.g. 8G), > 0")
    return float(m.group(1)) * _UNITS[m.group(2).upper()]


def available_memory() -> float | None:
    """The memory available to a new allocation now (bytes, /proc/meminfo's MemAvailable), or None where the
    system does not say."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024.0
    except OSError:
        return None
    return None


def memory_budget() -> tuple[float | None, str]:
    """(bytes a command may plan to use, where the figure comes from); (None, …) when nothing is known."""
    env = os.environ.get(BUDGET_ENV)
    if env:
        return parse_bytes(env), f"{BUDGET_ENV}"
    avail = available_memory()
    if avail is None:
        return None, "unknown"
    return AVAILABLE_SHARE * avail, f"{AVAILABLE_SHARE:.0%} of the {gib(avail)} available"


def gib(n: float) -> str:
    """Bytes for display: "3.2 GB" (GiB, 1024³), "640 MB" below 1 GB."""
    return f"{n / 1024**3:.1f} GB" if n >= 1024**3 else f"{n / 1024**2:.0f} MB"


def check_memory(field: str, estimate: float, what: str) -> None:
    """Raise ``ValueError`` (one line: the input, the estimate, the limit) when ``estimate`` bytes exceed the
    budget. ``field`` names the input that sized the work (e.g. "[sph] dp = 0.01 m"), ``what`` the work
    (e.g. "the tank's 96 M lattice points")."""
    budget, source = memory_budget()
    if budget is not None and estimate > budget:
        raise InputError(f"{field}: {what} need about {gib(estimate)} of memory, more than the budget of "
                         f"{gib(budget)} ({source}; set {BUDGET_ENV} to change it)")
