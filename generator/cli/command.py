"""The registry of sub-commands: a table of names, help lines and argument specs.

A table entry (`lazy`) names the function that runs the command as "module:function";
the module is imported only when that command runs, so `strapcal --help` and every
command pay only for what they use. A module may still register its own handler with
the `command` decorator (imported by `strapcal.cli.app._register_all`); such a module is
imported at start, so it should keep its top-level imports light.
"""

from __future__ import annotations

import argparse
import importlib
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

Handler = Callable[[argparse.Namespace], int]
Configure = Callable[[argparse.ArgumentParser], None]


@dataclass(frozen=True)
class Arg:
    """One `add_argument` call as data: its flags and keyword arguments."""

    flags: tuple[str, ...]
    options: dict[str, Any] = field(default_factory=dict)


def arg(*flags: str, **options: Any) -> Arg:
    """An argument spec, written as for `ArgumentParser.add_argument`."""
    return Arg(flags, options)


@dataclass(frozen=True)
class Command:
    """A sub-command: its help line, its arguments and what runs it — `target`
    ("module:function", imported on first use) or `handler` (already imported)."""

    name: str
    help: str
    args: tuple[Arg, ...] = ()
    target: str = ""
    configure: Configure | None = None
    handler: Handler | None = None

    def add_to(self, sub: Any) -> None:
        """Add this command's parser to the sub-parsers `sub`."""
        p = sub.add_parser(self.name, help=self.help, description=self.help)
        for a in self.args:
            p.add_argument(*a.flags, **a.options)
        if self.configure is not None:
            self.configure(p)
        p.set_defaults(command_entry=self)

    def run(self, args: argparse.Namespace) -> int:
        """Import the target (if lazy) and run it on the parsed arguments."""
        fn = self.handler
        if fn is None:
            module, _, name = self.target.partition(":")
            fn = getattr(importlib.import_module(module), name)
        return fn(args)


# name → Command, in the order `--help` lists them (insertion order).
COMMANDS: dict[str, Command] = {}


def lazy(name: str, help_text: str, target: str, *args: Arg) -> None:
    """Register a command whose module ("module:function") loads only when it runs."""
    COMMANDS[name] = Command(name, help_text, tuple(args), target=target)


def command(name: str, help_text: str, configure: Configure) -> Callable[[Handler], Handler]:
    """Register a sub-command from its own module: `configure` adds its arguments,
    the decorated function runs it."""

    def register(fn: Handler) -> Handler:
        COMMANDS[name] = Command(name, help_text, configure=configure, handler=fn)
        return fn

    return register
