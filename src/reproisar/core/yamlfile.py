"""Reading YAML and text files: every failure is one line naming the file (no traceback)."""

from __future__ import annotations

import stat
from pathlib import Path

import yaml

from .errors import ScenarioError

#: the largest YAML file read [bytes]: every config and scenario file of the project is a few kB
MAX_BYTES = 1 << 20
#: the most nodes a document may expand to, aliases counted at every use (a nested-alias bomb of a few
#: hundred bytes expands to billions)
MAX_NODES = 100_000
#: the largest integer magnitude accepted (a float's range; a 400-digit integer is no physical value)
MAX_INT = 2**1023


class _UniqueKeyLoader(yaml.SafeLoader):
    """YAML's safe loader, refusing a key given twice in one mapping (YAML keeps the last silently), a key
    that is not a scalar, and integers beyond a float's range."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            if not isinstance(key_node, yaml.ScalarNode):
                raise yaml.constructor.ConstructorError(
                    None, None, f"a key must be a name or a number, not a {key_node.id} (line "
                    f"{key_node.start_mark.line + 1})", key_node.start_mark)
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key!r} (line {key_node.start_mark.line + 1})", key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep)

    def construct_yaml_int(self, node):
        _refuse_yaml11_numeral(node, integer=True)
        value = super().construct_yaml_int(node)
        if abs(value) > MAX_INT:
            raise yaml.constructor.ConstructorError(
                None, None, f"integer of {len(str(abs(value)))} digits is beyond a float's range (line "
                f"{node.start_mark.line + 1})", node.start_mark)
        return value


    def construct_yaml_bool(self, node):
        if str(node.value).lower() not in ("true", "false"):  # yes/no/on/off: booleans only in YAML 1.1
            raise yaml.constructor.ConstructorError(
                None, None, f"{node.value!r} (line {node.start_mark.line + 1}) is a boolean only in YAML 1.1 (a "
                "string in YAML 1.2): write true or false, or quote it for the text", node.start_mark)
        return super().construct_yaml_bool(node)

    def construct_yaml_float(self, node):
        _refuse_yaml11_numeral(node, integer=False)
        return super().construct_yaml_float(node)


def _refuse_yaml11_numeral(node, integer: bool) -> None:
    """Refuse the numerals only YAML 1.1 reads as numbers (sexagesimal ``1:30`` = 90, hexadecimal ``0x2d`` = 45,
    binary ``0b11``, octal ``017`` = 15, digit groups ``4_5`` = 45): a config value that a reader, or a YAML 1.2
    parser, reads otherwise is never taken silently."""
    text = str(node.value)
    digits = text.lstrip("+-")
    kind = ("a sexagesimal (base-60) numeral" if ":" in digits
            else "a numeral with digit-group underscores" if "_" in digits
            else None if not integer
            else "a hexadecimal numeral" if digits[:2].lower() == "0x"
            else "a binary numeral" if digits[:2].lower() == "0b"
            else "an octal numeral" if len(digits) > 1 and digits[0] == "0" else None)
    if kind:
        raise yaml.constructor.ConstructorError(
            None, None, f"{text!r} (line {node.start_mark.line + 1}) is {kind} of YAML 1.1, which other YAML "
            "readers read differently: write the number in plain decimal (e.g. 45 or 45.0)", node.start_mark)


_UniqueKeyLoader.add_constructor("tag:yaml.org,2002:int", _UniqueKeyLoader.construct_yaml_int)
_UniqueKeyLoader.add_constructor("tag:yaml.org,2002:float", _UniqueKeyLoader.construct_yaml_float)
_UniqueKeyLoader.add_constructor("tag:yaml.org,2002:bool", _UniqueKeyLoader.construct_yaml_bool)


def _expanded_nodes(node, memo=None) -> int:
    """How many nodes ``node`` stands for with every alias expanded (memoized: linear in the document)."""
    memo = {} if memo is None else memo
    key = id(node)
    if key in memo:
        return memo[key]
    memo[key] = MAX_NODES + 1  # a node reached again while it is being counted: a recursive document
    if isinstance(node, yaml.SequenceNode):
        n = 1 + sum(_expanded_nodes(c, memo) for c in node.value)
    elif isinstance(node, yaml.MappingNode):
        n = 1 + sum(_expanded_nodes(k, memo) + _expanded_nodes(v, memo) for k, v in node.value)
    else:
        n = 1
    memo[key] = min(n, 10 * MAX_NODES)
    return memo[key]


def _read_text(path: Path) -> str:
    """The file's text: a regular file of at most :data:`MAX_BYTES`, UTF-8 (a FIFO, a device such as
    /dev/zero or a huge file is refused before it is read)."""
    try:
        st = path.stat()
        if path.is_dir():
            raise IsADirectoryError
        if not stat.S_ISREG(st.st_mode):
            raise ScenarioError(f"{path}: not a regular file (a FIFO, a device or a socket): not read")
        if st.st_size > MAX_BYTES:
            raise ScenarioError(f"{path}: {st.st_size} bytes, more than the {MAX_BYTES} a config or scenario "
                                "file may have: not read")
        with open(path, "rb") as fh:
            data = fh.read(MAX_BYTES + 1)
        if len(data) > MAX_BYTES:
            raise ScenarioError(f"{path}: more than {MAX_BYTES} bytes: not read")
        return data.decode("utf-8")
    except FileNotFoundError:
        raise ScenarioError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise ScenarioError(f"{path}: is a folder, not a file") from None
    except PermissionError:
        raise ScenarioError(f"{path}: not readable (permission denied)") from None
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"{path}: not UTF-8 text (byte {exc.start}: {exc.reason})") from None
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot be read ({exc.strerror})") from None


def load_yaml(path: str | Path):
    """Parse a YAML file; every failure is a one-line :class:`ScenarioError` naming the file.

    Duplicate keys are refused, and so are the numerals only YAML 1.1 reads as numbers (sexagesimal ``1:30``,
    hexadecimal ``0x2d``, binary, octal ``017``, digit groups ``4_5``) and the words only it reads as booleans
    (``yes``, ``no``, ``on``, ``off``). Note that YAML 1.1 reads ``1.5e7`` (no dot)
    as a string; the scenario and config checks then name the parameter and say so.

    Parameters
    ----------
    path : str or pathlib.Path
        The file [-].

    Returns
    -------
    object
        The parsed document [-].
    """
    path = Path(path)
    text = _read_text(path)
    try:
        loader = _UniqueKeyLoader(text)
        try:
            node = loader.get_single_node()
            if node is None:
                return None
            size = _expanded_nodes(node)
            if size > MAX_NODES:
                raise ScenarioError(f"{path}: expands to more than {MAX_NODES} YAML nodes (aliases counted at each "
                                    "use, or a recursive alias): refused as an alias bomb")
            return loader.construct_document(node)
        finally:
            loader.dispose()
    except RecursionError:
        raise ScenarioError(f"{path}: nested too deeply to read") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        what = getattr(exc, "problem", None) or str(exc)
        raise ScenarioError(f"{path}: not valid YAML{where}: {' '.join(str(what).split())}") from None


class _Dumper(yaml.SafeDumper):
    """Safe YAML with every list of numbers on one line."""


_Dumper.add_representer(list, lambda d, xs: d.represent_sequence(
    "tag:yaml.org,2002:seq", xs, flow_style=all(isinstance(x, (int, float)) for x in xs)))


def dump_yaml(data, path: str | Path) -> None:
    """Write ``data`` as safe YAML (keys in their order, lists of numbers on one line) that :func:`load_yaml`
    reads back.

    Parameters
    ----------
    data : object
        Mappings, lists and scalars [-].
    path : str or pathlib.Path
        The file [-].

    Returns
    -------
    None
        The file is written [-].
    """
    Path(path).write_text(yaml.dump(data, Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=120))
