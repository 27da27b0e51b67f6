"""Problems (YAML scenarios, from a file or a dict) and planning them."""

from __future__ import annotations

import copy
import json
import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

from . import _manipopt
from ._manipopt import Error, Result, Robot, Trajectory

__all__ = ["Problem", "plan", "plan_many"]


def _builtin(value: Any) -> Any:
    """NumPy arrays and scalars as plain Python values (json.dumps' fallback)."""
    if hasattr(value, "tolist"):
        return value.tolist()
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    raise TypeError(f"{type(value).__name__} is not a config value")


class _YamlText(str):
    """An override value given as YAML text ("key=value" strings, as the CLI's --set)."""


def _override_items(overrides: Any) -> List[Tuple[str, Any]]:
    """{key: value} or ["key=value", ...] (the value then YAML text, as after --set)."""
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        items = list(overrides.items())
    elif isinstance(overrides, (list, tuple)) and all(isinstance(o, str) for o in overrides):
        items = []
        for text in overrides:
            key, equals, value = text.partition("=")
            if not equals or not key:
                raise Error(f"expected key.path=value, got '{text}'", "override")
            items.append((key, _YamlText(value)))
    else:
        raise Error("expected a dict {key: value} or a list of 'key=value' strings, got "
                    f"{type(overrides).__name__}", "", "overrides")
    for key, _ in items:
        if not isinstance(key, str):
            raise Error(f"keys are str key paths, got {key!r}", "", "overrides")
    return items


def _yaml_value(value: Any) -> str:
    """A Python value as YAML text for an override (JSON is YAML)."""
    if isinstance(value, _YamlText):
        return str(value)
    try:
        return json.dumps(value, default=_builtin)
    except (TypeError, ValueError) as e:
        raise Error(str(e)) from None


def _schema() -> Dict[str, Tuple[str, str, bool, Any]]:
    """path -> (default text, doc, is_section, default value), from the C++ spec."""
    if not hasattr(_schema, "cache"):
        _schema.cache = {p: (d, doc, s, v) for p, d, doc, s, v in _manipopt._config_schema()}
    return _schema.cache


def _schema_path(key: str) -> str:
    """ "obstacles.0.radius" -> "obstacles.K.radius" (the schema's list-item spelling)."""
    return ".".join("K" if part.isdigit() else part for part in key.split("."))


_MISSING = object()


def _lookup(tree: Any, parts: Sequence[str]) -> Any:
    for part in parts:
        if isinstance(tree, dict) and part in tree:
            tree = tree[part]
        elif isinstance(tree, list) and part.isdigit() and int(part) < len(tree):
            tree = tree[int(part)]
        else:
            return _MISSING
    return tree


class _Section:
    """problem.trajectory.duration: attribute access to one section of the config."""

    def __init__(self, problem: "Problem", path: str) -> None:
        object.__setattr__(self, "_problem", problem)
        object.__setattr__(self, "_path", path)

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__"):
            raise AttributeError(name)
        return self._problem._attribute(f"{self._path}.{name}")

    def __setattr__(self, name: str, value: Any) -> None:
        self._problem.set(f"{self._path}.{name}", value)

    def __dir__(self) -> List[str]:
        return [k.split(".")[-1] for k in _manipopt._allowed_keys(_schema_path(self._path))]

    def __repr__(self) -> str:
        return f"<manipopt.Problem section {self._path}: {self._problem.get(self._path)!r}>"


class Problem:
    """A planning problem: a scenario in the YAML schema of ``manipopt solve``.

    Build one with :meth:`from_yaml` or :meth:`from_dict`; both check everything the CLI
    checks (unknown keys, types, ranges, files) and raise :class:`manipopt.Error` with the
    CLI's one-line message. Keys are read and set by their YAML path, as attributes
    (``problem.trajectory.support_states = 41``) or by name
    (``problem["manipulability.covariance"]``, :meth:`get`, :meth:`set`); a set value is
    validated at once and a bad one raises, leaving the problem unchanged.
    """

    def __init__(self, *, path: Optional[str] = None, text: Optional[str] = None,
                 source: str = "", base_dir: str = ".",
                 overrides: Sequence[Tuple[str, Any]] = (),
                 package_paths: Sequence[str] = ()) -> None:
        object.__setattr__(self, "_path", path)
        object.__setattr__(self, "_text", text)
        object.__setattr__(self, "_source", source or (path or "<dict>"))
        object.__setattr__(self, "_base_dir", base_dir)
        object.__setattr__(self, "_overrides", list(overrides))
        object.__setattr__(self, "_package_paths", [os.fspath(p) for p in package_paths])
        object.__setattr__(self, "_loaded", self._load(self._overrides))

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_yaml(cls, path: Union[str, os.PathLike],
                  overrides: Union[Mapping[str, Any], Sequence[str], None] = None,
                  package_paths: Sequence[str] = ()) -> "Problem":
        """Loads a scenario file. ``overrides`` maps key paths to values, as the CLI's
        ``--set key.path=value`` (list items by index: ``{"state_priors.0.index": 4}``), or is
        a list of such "key=value" strings; relative paths in the file are relative to its
        folder."""
        if not isinstance(path, (str, os.PathLike)):
            raise Error(f"expected a path, got {type(path).__name__}", "", "path")
        return cls(path=os.fspath(path), overrides=_override_items(overrides),
                   package_paths=package_paths)

    @classmethod
    def from_dict(cls, config: Mapping[str, Any], base_dir: Union[str, os.PathLike, None] = None,
                  package_paths: Sequence[str] = (), source: str = "<dict>") -> "Problem":
        """A scenario given as nested dicts and lists with the YAML file's keys (NumPy arrays
        are accepted as lists). Relative paths (robot.urdf, obstacle files) are relative to
        ``base_dir``, by default the current folder. Errors name ``source`` and the key."""
        if not isinstance(config, Mapping):
            raise Error(f"expected a dict of config keys, got {type(config).__name__}", source)
        # One key per line, so that an error's line still points at its key in the text.
        text = json.dumps(config, indent=1, default=_builtin)
        return cls(text=text, source=source, base_dir=os.fspath(base_dir or os.getcwd()),
                   package_paths=package_paths)

    def _load(self, overrides: Sequence[Tuple[str, Any]]) -> "_manipopt.LoadedProblem":
        texts = [f"{key}={_yaml_value(value)}" for key, value in overrides]
        if self._path is not None:
            return _manipopt.LoadedProblem.from_yaml(self._path, texts, self._package_paths)
        # A dict's text is made here: errors name its key but no line of it.
        return _manipopt.LoadedProblem.from_text(self._text, self._source, self._base_dir, texts,
                                                 self._package_paths, True)

    def copy(self) -> "Problem":
        """An independent copy (the robot model is shared: it is immutable)."""
        twin = object.__new__(Problem)
        for name in ("_path", "_text", "_source", "_base_dir", "_loaded"):
            object.__setattr__(twin, name, getattr(self, name))
        object.__setattr__(twin, "_overrides", copy.deepcopy(self._overrides))
        object.__setattr__(twin, "_package_paths", list(self._package_paths))
        return twin

    def with_overrides(self, overrides: Optional[Mapping[str, Any]] = None,
                       **keys: Any) -> "Problem":
        """A copy with some keys set: ``problem.with_overrides({"planner": "zhang_qp"})``."""
        twin = self.copy()
        for key, value in _override_items(overrides) + list(keys.items()):
            twin.set(key, value)
        return twin

    # ------------------------------------------------------------------ keys
    def set(self, key: str, value: Any) -> None:
        """Sets ``key`` (a YAML key path) to ``value`` and validates the problem; raises
        manipopt.Error naming the key, and leaves the problem unchanged, if it is refused."""
        overrides = self._overrides + [(key, value)]
        loaded = self._load(overrides)
        object.__setattr__(self, "_overrides", overrides)
        object.__setattr__(self, "_loaded", loaded)

    def get(self, key: str, default: Any = _MISSING) -> Any:
        """The value of ``key``: as the file (and any set) gives it, else the schema's default
        (None where the default is not a plain value). Raises manipopt.Error for an unknown
        key unless ``default`` is given."""
        value = _lookup(self.config, key.split("."))
        if value is not _MISSING:
            return value
        entry = _schema().get(_schema_path(key))
        if entry is None:
            if default is not _MISSING:
                return default
            raise Error("unknown config key (docs/config.md lists them)", self._source, key)
        return copy.deepcopy(entry[3])

    def __getitem__(self, key: str) -> Any:
        return self.get(key)

    def __setitem__(self, key: str, value: Any) -> None:
        self.set(key, value)

    def _attribute(self, key: str) -> Any:
        value = _lookup(self.config, key.split("."))
        is_section = any(p.startswith(_schema_path(key) + ".") for p in _schema())
        if is_section and (value is _MISSING or isinstance(value, dict)):
            return _Section(self, key)
        if value is _MISSING and _schema_path(key) not in _schema():
            raise AttributeError(f"no config key {key!r} (docs/config.md lists them)")
        return self.get(key)

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):
            raise AttributeError(name)
        return self._attribute(name)

    def __setattr__(self, name: str, value: Any) -> None:
        if name.startswith("_") or name in type(self).__dict__:
            object.__setattr__(self, name, value)
        else:
            self.set(name, value)

    def __dir__(self) -> List[str]:
        return sorted(set(super().__dir__()) | set(_manipopt._allowed_keys("")))

    # ------------------------------------------------------------------ what it holds
    @property
    def config(self) -> Dict[str, Any]:
        """The config as given (file or dict) with every set key applied, as plain values."""
        if self._text is not None:
            text = self._text
        else:
            with open(self._path, encoding="utf-8") as f:
                text = f.read()
        texts = [f"{key}={_yaml_value(value)}" for key, value in self._overrides]
        tree = _manipopt._config_tree(text, self._source, texts)
        return tree if isinstance(tree, dict) else {}

    @property
    def robot(self) -> Robot:
        """The robot the problem was checked against."""
        return self._loaded.robot

    @property
    def dof(self) -> int:
        """The robot's number of moving joints."""
        return self._loaded.robot.dof

    @property
    def source(self) -> str:
        """The file (or source name) errors name."""
        return self._source

    @property
    def overrides(self) -> Dict[str, Any]:
        """The keys set on top of the file or dict, in order."""
        return dict(self._overrides)

    @property
    def warnings(self) -> List[str]:
        """What ``manipopt validate`` warns about."""
        return list(self._loaded.warnings)

    def __repr__(self) -> str:
        return (f"<manipopt.Problem {self._source}: {self.robot.name}, "
                f"{self._loaded.support_states} support states>")


def _initial_trajectory(initial: Union[None, Result, Trajectory]) -> Optional[Trajectory]:
    if initial is None or isinstance(initial, Trajectory):
        return initial
    if isinstance(initial, Result):
        return initial.trajectory
    raise Error(f"expected a Result or a Trajectory, got {type(initial).__name__}", "", "initial")


def plan(problem: Problem, initial: Union[None, Result, Trajectory] = None) -> Result:
    """Plans ``problem`` as ``manipopt solve`` does and returns the Result.

    ``initial`` (a previous Result or a Trajectory) warm-starts the solver instead of the
    configured initialisation: replanning after the goal or an obstacle moved. Bad input raises
    manipopt.Error; a plan that fails its requirements is returned with ``ok`` False."""
    if not isinstance(problem, Problem):
        raise Error(f"expected a manipopt.Problem, got {type(problem).__name__}", "", "problem")
    return _manipopt._plan(problem._loaded, _initial_trajectory(initial))


def plan_many(problems: Iterable[Problem], threads: Optional[int] = None) -> List[Result]:
    """Plans every problem on ``threads`` worker threads (default: every core) with the GIL
    released. Results come in input order and equal planning them one by one; the first
    problem (in input order) that raises makes the whole call raise."""
    problems = list(problems)
    for i, p in enumerate(problems):
        if not isinstance(p, Problem):
            raise Error(f"expected a manipopt.Problem, got {type(p).__name__}", "",
                        f"problems[{i}]")
    if threads is None:
        threads = os.cpu_count() or 1
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise Error(f"must be a whole number >= 1, got {threads!r}", "", "threads")
    return _manipopt._plan_many([p._loaded for p in problems], threads)
