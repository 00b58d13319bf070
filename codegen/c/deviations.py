"""The MISRA C:2012 deviations of the generated C routine (cppcheck's MISRA
add-on), each with the rule, where it occurs and why it stays; they are listed
in the routine's header so a reviewer sees them with the code."""

from __future__ import annotations

# (rule, where, why)
DEVIATIONS: tuple[tuple[str, str, str], ...] = ()
