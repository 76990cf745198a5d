"""Set entries of OpenFOAM dictionaries as text: comments, layout and digits kept.

``foamDictionary -set`` of v1912 rewrites the whole file: it drops every
comment, rounds numbers to 6 digits and evaluates ``#eval`` entries for good.
foamlib keeps comments but re-formats the entries it writes (alignment,
sub-dictionary layout, numbers through ``float``). This module replaces only
the characters of one entry's value with the text the user typed, so a file
differs from its previous version in exactly that value:

- entries are addressed by keyword, ``a/b`` for ``b`` inside the
  sub-dictionary ``a`` (any depth); where a keyword occurs more than once
  the last occurrence is edited (the one OpenFOAM reads);
- an unknown entry is refused with the list of the entries at that level
  (and the nearest name); so is an entry whose value is computed
  (``#eval``, ``#calc``, ``#codeStream``): derived values belong in a file
  users do not edit;
- a value is a primitive (``1e-4``, ``(600 0 0)``, ``"../gas"``) or a
  sub-dictionary ``{ prism 1; }``; it must be balanced and hold no ``;``
  outside braces;
- a trailing ``// comment`` on the same line keeps its column where the new
  value leaves room.

Usage::

    python -m dustyfoam set <case> <dictFile> <entry> <value> [<entry> <value> ...]
    python -m dustyfoam get <case> <dictFile> <entry>
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass
from pathlib import Path

PUNCTUATION = frozenset(';{}"')
"""Characters that end a word token (parentheses nest inside words)."""

COMPUTED = ("#eval", "#calc", "#codeStream")
"""Directives whose value is computed from other entries."""


class DictEditError(ValueError):
    """A refused edit: unknown entry, computed entry, malformed value or file."""


@dataclass
class Entry:
    """One keyword entry of a dictionary and where its text lies.

    ``value_start:value_end`` is the value's text: for a primitive entry up to
    (not including) its ``;``, for a sub-dictionary the braces included.
    ``end`` is just past the entry (past the ``;`` or the ``}``).
    """

    keyword: str
    value_start: int
    value_end: int
    end: int
    children: list[Entry] | None = None
    start: int = -1
    """Where the keyword begins."""

    @property
    def is_dict(self) -> bool:
        return self.children is not None


@dataclass
class Scanner:
    """A position in OpenFOAM dictionary text, with the tokenizer's steps."""

    text: str
    pos: int = 0

    def at_end(self) -> bool:
        return self.pos >= len(self.text)

    def peek(self) -> str:
        return self.text[self.pos] if self.pos < len(self.text) else ""

    def line(self) -> int:
        return self.text.count("\n", 0, self.pos) + 1

    def fail(self, message: str) -> DictEditError:
        return DictEditError(f"line {self.line()}: {message}")

    def skip_space(self) -> None:
        """Skip white space and // and /* */ comments."""
        t = self.text
        while self.pos < len(t):
            c = t[self.pos]
            if c.isspace():
                self.pos += 1
            elif t.startswith("//", self.pos):
                nl = t.find("\n", self.pos)
                self.pos = len(t) if nl < 0 else nl + 1
            elif t.startswith("/*", self.pos):
                close = t.find("*/", self.pos + 2)
                if close < 0:
                    raise self.fail("unterminated /* comment")
                self.pos = close + 2
            else:
                return

    def skip_string(self) -> None:
        """Skip a double-quoted string (backslash escapes) starting at pos."""
        t = self.text
        i = self.pos + 1
        while i < len(t):
            if t[i] == "\\":
                i += 2
                continue
            if t[i] == '"':
                self.pos = i + 1
                return
            i += 1
        raise self.fail("unterminated string")

    def word(self) -> str:
        """Read a word token; balanced parentheses belong to it (div(phi,U))."""
        t = self.text
        start = self.pos
        depth = 0
        while self.pos < len(t):
            c = t[self.pos]
            if c.isspace() or c in PUNCTUATION or t.startswith("//", self.pos):
                break
            if c == "(":
                depth += 1
            elif c == ")":
                if depth == 0:
                    break
                depth -= 1
            self.pos += 1
        if self.pos == start:
            raise self.fail(f"expected a keyword, found {t[start:start + 20]!r}")
        return t[start:self.pos]

    def token(self) -> str:
        """Read one keyword-like token: a word or a quoted string."""
        if self.peek() == '"':
            start = self.pos
            self.skip_string()
            return self.text[start:self.pos]
        return self.word()

    def primitive_end(self) -> int:
        """Position of the ``;`` that ends the primitive value at pos."""
        t = self.text
        depth = 0
        while self.pos < len(t):
            self.skip_space()
            if self.at_end():
                break
            c = t[self.pos]
            if c == '"':
                self.skip_string()
                continue
            if c in "({[":
                depth += 1
            elif c in ")}]":
                if depth == 0:
                    raise self.fail(f"unbalanced {c!r}")
                depth -= 1
            elif c == ";" and depth == 0:
                return self.pos
            self.pos += 1
        raise self.fail("value without a closing ';'")


def _directive(s: Scanner) -> None:
    """Skip a directive entry (#include "file", #inputMode merge, #remove (a b))."""
    s.word()
    s.skip_space()
    if s.peek() == "(":
        depth = 0
        while not s.at_end():
            c = s.peek()
            depth += c == "("
            depth -= c == ")"
            s.pos += 1
            if depth == 0:
                break
    elif s.peek() and s.peek() not in "};":
        s.token()
    s.skip_space()
    if s.peek() == ";":
        s.pos += 1


def _entries(s: Scanner, closing: str) -> list[Entry]:
    """Parse dictionary entries until ``closing`` ('}' or '' for the file end)."""
    entries: list[Entry] = []
    while True:
        s.skip_space()
        c = s.peek()
        if c == closing:
            return entries
        if c == "" or c == "}":
            raise s.fail("unbalanced '}'" if c == "}" else "missing '}'")
        if c == ";":
            s.pos += 1
        elif c == "#":
            _directive(s)
        elif c == "$":
            s.word()
            s.skip_space()
            if s.peek() == ";":
                s.pos += 1
        else:
            entries.append(_entry(s))


def _entry(s: Scanner) -> Entry:
    """Parse one keyword entry at the scanner's position."""
    begin = s.pos
    keyword = s.token()
    s.skip_space()
    start = s.pos
    if s.peek() == "{":
        s.pos += 1
        children = _entries(s, "}")
        s.pos += 1
        return Entry(keyword, start, s.pos, s.pos, children, begin)
    end = s.primitive_end()
    s.pos = end + 1
    return Entry(keyword, start, end, s.pos, None, begin)


def parse(text: str) -> list[Entry]:
    """The top-level entries of a dictionary file's text (FoamFile header included)."""
    return _entries(Scanner(text), "")


def find(entries: list[Entry], path: str) -> Entry:
    """The entry at ``a/b/c``: the last occurrence at each level."""
    level = entries
    parts = [p for p in path.split("/") if p]
    if not parts:
        raise DictEditError("empty entry name")
    found: Entry | None = None
    for depth, name in enumerate(parts):
        matches = [e for e in level if e.keyword == name]
        if not matches:
            raise DictEditError(_unknown(parts, depth, level))
        found = matches[-1]
        if depth + 1 < len(parts):
            if not found.is_dict:
                raise DictEditError(f"'{'/'.join(parts[:depth + 1])}' is not a sub-dictionary")
            level = found.children or []
    assert found is not None
    return found


def _unknown(parts: list[str], depth: int, level: list[Entry]) -> str:
    """Message naming the unknown entry and the entries that exist there."""
    where = "/".join(parts[:depth]) or "the top level"
    names = [e.keyword for e in level if e.keyword != "FoamFile"]
    message = f"unknown entry '{'/'.join(parts[:depth + 1])}': no '{parts[depth]}' in {where}"
    close = difflib.get_close_matches(parts[depth], names, n=1)
    if close:
        message += f" (did you mean '{close[0]}'?)"
    return message + f"; entries there: {', '.join(dict.fromkeys(names))}"


def check_value(value: str) -> str:
    """The value stripped; refused when unbalanced or holding a bare ';'."""
    v = value.strip()
    if not v:
        raise DictEditError("empty value")
    is_dict = v.startswith("{")
    try:
        entries = _entries(Scanner(f"x {v}" if is_dict else f"x {v};"), "")
    except DictEditError as err:
        raise DictEditError(f"malformed value {v!r}: {err}") from None
    span = (entries[0].end if is_dict else entries[0].value_end) - 2 if entries else -1
    if len(entries) != 1 or span != len(v):
        raise DictEditError(f"malformed value {v!r}: one value or one {{ ... }} block expected")
    return v


def _is_computed(text: str, entry: Entry) -> bool:
    value = text[entry.value_start:entry.value_end]
    return any(d in value for d in COMPUTED)


def _replacement(text: str, entry: Entry, value: str) -> tuple[int, int, str]:
    """The span to replace and its new text (the ';' added or dropped on a change of kind)."""
    new_is_dict = value.startswith("{")
    if entry.is_dict:
        return entry.value_start, entry.end, value if new_is_dict else value + ";"
    if new_is_dict:
        return entry.value_start, entry.end, value
    return entry.value_start, entry.value_end, value


def _keep_comment_column(text: str, tail: int, growth: int) -> tuple[int, str]:
    """Re-space a same-line comment after ``tail``: where the old gap ends, the new gap.

    The gap shrinks (to one space at least) or grows by the value's change of
    length, so the comment keeps its column; no comment: the text is kept.
    """
    line_end = text.find("\n", tail)
    line_end = len(text) if line_end < 0 else line_end
    rest = text[tail:line_end]
    gap = len(rest) - len(rest.lstrip(" "))
    if gap == 0 or not rest[gap:].startswith(("//", "/*")):
        return tail, ""
    return tail + gap, " " * max(1, gap - growth)


def set_entry(text: str, path: str, value: str) -> str:
    """``text`` with the value of entry ``path`` replaced by ``value`` verbatim."""
    v = check_value(value)
    entry = find(parse(text), path)
    if _is_computed(text, entry):
        raise DictEditError(
            f"entry '{path}' is computed ({text[entry.value_start:entry.value_end].strip()});"
            " change the entries it is computed from"
        )
    start, end, new = _replacement(text, entry, v)
    if "\n" in text[start:end] or "\n" in new:
        return text[:start] + new + text[end:]
    tail = end + 1 if text.startswith(";", end) else end
    gap_end, gap = _keep_comment_column(text, tail, len(new) - (end - start))
    if not gap:
        return text[:start] + new + text[end:]
    return text[:start] + new + text[end:tail] + gap + text[gap_end:]


def remove_entry(text: str, path: str) -> str:
    """``text`` without the entry ``path`` (its last occurrence), keyword to
    ``;`` or ``}``, with the rest of its line when only blanks or a comment
    follow and its line when it stood alone on it."""
    entry = find(parse(text), path)
    line_start = text.rfind("\n", 0, entry.start) + 1
    line_end = text.find("\n", entry.end)
    line_end = len(text) if line_end < 0 else line_end
    rest = text[entry.end:line_end].strip()
    end = line_end if not rest or rest.startswith(("//", "/*")) else entry.end
    if not text[line_start:entry.start].strip() and end == line_end:
        return text[:line_start] + text[min(line_end + 1, len(text)):]
    begin = entry.start
    if end == line_end:
        while begin > line_start and text[begin - 1] in " \t":
            begin -= 1  # the blanks after the entry before it on the line
    while end < line_end and text[end] in " \t":
        end += 1  # the blanks up to the next entry on the line
    return text[:begin] + text[end:]


def remove_entries(case: Path, name: str, paths: list[str]) -> Edit:
    """Remove several entries of one file; an unknown entry is refused before
    the file is written."""
    path = resolve_file(Path(case), name)
    before = text = path.read_text()
    changes = []
    for entry in paths:
        try:
            old = get_entry(text, entry)
        except DictEditError as err:
            raise DictEditError(str(err) + _include_hint(text)) from None
        text = remove_entry(text, entry)
        changes.append((entry, old, ""))
    path.write_text(text)
    return Edit(path, before, text, changes)


def get_entry(text: str, path: str) -> str:
    """The text of the value of entry ``path`` (without its ';')."""
    entry = find(parse(text), path)
    return text[entry.value_start:entry.value_end].strip()


def resolve_file(case: Path, name: str) -> Path:
    """``case/name``, else ``case/constant/name`` or ``case/system/name``."""
    for candidate in (case / name, case / "constant" / name, case / "system" / name):
        if candidate.is_file():
            return candidate
    raise DictEditError(f"no dictionary {name} in {case} (nor in its constant/ or system/)")


@dataclass
class Edit:
    """One file's edit: its path, the text before and after, (entry, old, new) of each value."""

    path: Path
    before: str
    after: str
    changes: list[tuple[str, str, str]]

    def diff(self) -> str:
        """The unified diff of the edit."""
        return "".join(difflib.unified_diff(
            self.before.splitlines(keepends=True), self.after.splitlines(keepends=True),
            fromfile=str(self.path), tofile=str(self.path)))


def set_entries(case: Path, name: str, pairs: list[tuple[str, str]], write: bool = True) -> Edit:
    """Set several entries of one file; all are checked before the file is written.

    ``write=False`` only checks and returns the edit.
    """
    path = resolve_file(Path(case), name)
    before = text = path.read_text()
    changes = []
    for entry, value in pairs:
        try:
            old = get_entry(text, entry)
        except DictEditError as err:
            raise DictEditError(str(err) + _include_hint(text)) from None
        text = set_entry(text, entry, value)
        changes.append((entry, old, get_entry(text, entry)))
    if write:
        path.write_text(text)
    return Edit(path, before, text, changes)


def set_values(case: Path, name: str, **entries: str) -> Edit:
    """``set_entries`` with the entries as keywords (``nParcels="400"``); entries of
    sub-dictionaries by ``**{"rebound/A": "0.03"}``."""
    return set_entries(case, name, list(entries.items()))


def _include_hint(text: str) -> str:
    """Where an unknown entry may live instead: the files this one #includes."""
    files = re.findall(r'#include(?:IfPresent)?\s+"([^"]+)"', text)
    return f"; this file #includes {', '.join(files)}: set such entries there" if files else ""
