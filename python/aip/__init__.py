"""aip: agent-independent task planning, from Python.

A Compilation loads a procedure's .aip files once, plans a problem, translates the plan for an
agent and generates what that agent executes (docs/embedding.md)::

    import aip
    c = aip.Compilation()
    c.load(["examples/replace-pcb.aip"], agent="puma-560")
    plan = c.plan("replace-board-7")
    translation = c.translate(plan, "puma-560")
    print(c.generate(translation, "val2"))

Every step that fails raises an aip.Error carrying the diagnostics it reported (file, line,
column, severity, message, notes; str() of one is its clang-style text).
"""

from __future__ import annotations

import os
from typing import Iterable, Mapping, Optional, Union

from . import _aip
from ._aip import Binding, Diagnostic, Link, Location, Note, Plan, Relation, Step, Translation

__all__ = [
    "Binding", "Compilation", "Diagnostic", "Error", "LimitError", "Link", "LoadError", "Location", "NoPlanError",
    "Note", "Plan", "RejectedError", "Relation", "Step", "Translation", "UnknownNameError", "version",
]

version: str = _aip.version


class Error(Exception):
    """A step of the compilation failed; `diagnostics` says where and why."""

    def __init__(self, message: str, diagnostics: list[Diagnostic]):
        super().__init__(message)
        self.diagnostics = diagnostics

    def __str__(self) -> str:
        text = "".join(str(d) for d in self.diagnostics)
        return super().__str__() + ("\n" + text if text else "")


class LoadError(Error):
    """A file could not be read (`unreadable`) or has errors."""

    def __init__(self, message: str, diagnostics: list[Diagnostic], unreadable: bool):
        super().__init__(message, diagnostics)
        self.unreadable = unreadable


class UnknownNameError(Error, LookupError):
    """No problem, agent or target of that name (the diagnostic suggests the closest)."""


class NoPlanError(Error):
    """The planner proved the problem has no plan; `plan` is the nearest partial plan."""

    def __init__(self, message: str, diagnostics: list[Diagnostic], plan: Plan):
        super().__init__(message, diagnostics)
        self.plan = plan


class LimitError(Error):
    """A limit stopped a search before it decided; `result` is what it had (a Plan or Translation)."""

    def __init__(self, message: str, diagnostics: list[Diagnostic], result: Union[Plan, Translation]):
        super().__init__(message, diagnostics)
        self.result = result


class RejectedError(Error):
    """The agent cannot perform the plan; `translation.rejections` gives every reason."""

    def __init__(self, message: str, diagnostics: list[Diagnostic], translation: Translation):
        super().__init__(message, diagnostics)
        self.translation = translation


def _installed_data_root() -> str:
    """share/aip of the prefix this package is installed in (PREFIX/lib/python3/dist-packages/aip)."""
    prefix = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))))
    share = os.path.join(prefix, "share", "aip")
    return share if os.path.isfile(os.path.join(share, "stdlib", "primitives.aip")) else ""


class Compilation:
    """One procedure's sources, model, plans and translations (pipeline::Compilation)."""

    def __init__(self, include_dirs: Iterable[str] = (), data_root: Optional[str] = None, max_nodes: int = 0,
                 timeout: float = 0.0):
        """`include_dirs`: folders searched for imports; `data_root`: the folder of stdlib/ and agents/
        (default: the installed package's); `max_nodes`, `timeout` (seconds): the planner's limits
        (0: the defaults, 20,000 refinements and no time limit)."""
        self._c = _aip.Compilation(list(include_dirs), data_root if data_root is not None else _installed_data_root(),
                                   max_nodes, timeout)
        self._seen = 0

    # --- diagnostics ---------------------------------------------------------------------------
    @property
    def diagnostics(self) -> list[Diagnostic]:
        """Every diagnostic reported so far (warnings too)."""
        return self._c.diagnostics(0)

    def _new(self) -> list[Diagnostic]:
        out = self._c.diagnostics(self._seen)
        self._seen = self._c.diagnostic_count()
        return out

    # --- steps ---------------------------------------------------------------------------------
    def load(self, files: Union[str, Iterable[str]], agent: Optional[str] = None, any_agent: bool = False) -> None:
        """Reads `files` and their imports once and analyses them. With `agent` (or `any_agent`), the
        shipped agent models are analysed too when the files do not define that agent (any agent)."""
        names = [files] if isinstance(files, str) else list(files)
        if not self._c.load(names, agent, any_agent):
            self._load_failed(", ".join(names))

    def load_text(self, name: str, text: str, agent: Optional[str] = None, any_agent: bool = False) -> None:
        """The same for one text held in memory, named `name` in diagnostics."""
        if not self._c.load_text(name, text, agent, any_agent):
            self._load_failed(name)

    def _load_failed(self, what: str) -> None:
        diagnostics = self._new()
        if self._c.loaded and not any(d.severity == "error" for d in diagnostics):
            raise Error("this compilation has loaded its files already", diagnostics)
        raise LoadError(f"cannot load {what}", diagnostics, self._c.unreadable)

    @property
    def problems(self) -> list[str]:
        return self._c.problems()

    @property
    def agents(self) -> list[str]:
        return self._c.agents()

    @property
    def targets(self) -> list[str]:
        return self._c.targets()

    @property
    def data_root(self) -> str:
        return self._c.data_root

    def plan(self, problem: str = "") -> Plan:
        """The agent-independent plan of `problem` (the only one for ""). Raises UnknownNameError,
        NoPlanError or LimitError."""
        plan = self._c.plan(problem)
        diagnostics = self._new()
        if plan is None:
            raise UnknownNameError(f"no problem {problem!r} to plan" if problem else "which problem?", diagnostics)
        if plan.status == "limit":
            raise LimitError(f"planning {plan.problem} stopped: {plan.limit}", diagnostics, plan)
        if not plan.found:
            raise NoPlanError(f"no plan for {plan.problem}: {plan.failure}", diagnostics, plan)
        return plan

    def translate(self, plan: Plan, agent: str, method: str = "endpoint", max_orderings: int = 10_000,
                  max_frontier: int = 20_000, check: bool = True) -> Translation:
        """`plan` translated for `agent` by the endpoint or closure method. Raises UnknownNameError;
        a rejection raises RejectedError (LimitError at a limit) unless `check` is false, when the
        rejected Translation is returned and nothing is reported."""
        if method not in ("endpoint", "closure"):
            raise ValueError(f"method is endpoint or closure, not {method!r}")
        t = self._c.translate(plan, agent, method, max_orderings, max_frontier, not check)
        diagnostics = self._new()
        if t is None:
            raise UnknownNameError(f"no agent {agent!r}", diagnostics)
        if check and not t.accepted:
            if t.limit:
                raise LimitError(f"translating {plan.problem} for {agent} stopped at a limit", diagnostics, t)
            raise RejectedError(f"{agent} was rejected for {plan.problem}", diagnostics, t)
        return t

    def generate(self, of: Union[Plan, Translation], target: str, options: Optional[Mapping[str, object]] = None,
                 document: str = "program", artifacts: bool = False):
        """What backend `target` writes: from a Translation the agent's `program` (or, with
        document="translation", the translation document), from a Plan the plan document.
        `options` are the target's (`aipc --list-targets`). Returns the text, or with `artifacts`
        (text, [(suffix, content, what), ...]) including side files."""
        if document not in ("program", "translation"):
            raise ValueError(f"document is program or translation, not {document!r}")
        pairs = [f"{k}={_option_text(v)}" for k, v in (options or {}).items()]
        out = self._c.generate(of, target, pairs, document)
        diagnostics = self._new()
        if out is None:
            if any(d.id.startswith("compile_unknown_target") for d in diagnostics):
                raise UnknownNameError(f"no target {target!r}", diagnostics)
            raise Error(f"{target} could not generate it", diagnostics)
        return (out.text, list(out.artifacts)) if artifacts else out.text


def _option_text(v: object) -> str:
    if isinstance(v, bool):
        return "yes" if v else "no"
    return str(v)
