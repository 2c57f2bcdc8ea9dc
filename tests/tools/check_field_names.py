#!/usr/bin/env python3
"""Checks that every field row's C++ member is spelled as its scenario key.

The rule (include/trackline/core/fields.hpp, "the naming rule"): a row
`number<&S::a, &T::b>({...})` (or choice<>, section<>, list<>, coordinates<>, text<>)
has the key `b`, the last member, or `a_b`, the member path joined by '_' (a key flattened
from a nested struct: controller.sold_time_constant is TlcParams::sold.time_constant). A row
whose description states no key gets the joined path from the C++ (detail::member_key), so
it follows the rule by construction; a row that states the key its members give is refused
(one way to write a row), and a stated key (a NumberInfo constant, a helper such as
seed_info) is checked against the rule.
embed<&S::m>() has no key of its own (m's keys are spliced in at S's level).

It scans every field table, `fields(std::type_identity<S>) noexcept { ... }`, in include/,
src/ and tests/parts/ of the source tree given as the argument. A row it cannot read is a
failure, not a skip: whatever a table holds besides the rows it knows (and the two rows the
registries build, detail::vessel_model_field<I>() and the paths' EmbeddedFields, whose C++
side is a tuple element, not a named member) fails the check, so a new way of writing rows
has to be taught here. The registered vessels' section keys are checked too: a section key
is the vessel's `name` with '-' spelled '_' (test-boat -> test_boat), or empty (embedded).

The Python classes take their attribute names from the same keys (python/src/module.cpp,
bind_fields: `cls.def_property(key, ...)` with `key = f.key`), so the attributes are the C++
members too; tests/python/test_params.py checks the module's `_fields` against tables(),
read here.

Usage: check_field_names.py SOURCE_DIR     exit 0 when every row follows the rule.
"""

import pathlib
import re
import sys

ROOTS = ("include", "src", "tests/parts")
SUFFIXES = (".hpp", ".cpp", ".in")
KINDS = ("number", "choice", "section", "list", "coordinates", "text", "embed")

TABLE = re.compile(r"constexpr\s+auto\s+fields\(\s*std::type_identity<(\w+)>\s*\)\s*noexcept\s*\{")
ANY_TABLE = re.compile(r"\bfields\(\s*std::type_identity<")
ROW = re.compile(r"\b(" + "|".join(KINDS) + r")<")
MEMBER = re.compile(r"^&(\w+)::(\w+)$")
KEY = re.compile(r'^\{\s*\.key\s*=\s*"([^"]*)"')
INFO_NAME = re.compile(r"^(\w+)::(\w+)$")
# A function that builds a row's NumberInfo from its doc, its key a literal (sea.hpp's seed_info).
INFO_HELPER = re.compile(r"constexpr\s+NumberInfo\s+(\w+)\(\s*std::string_view\s+\w+\s*\)\s*noexcept\s*\{\s*"
                         r"return\s*\{\s*\.key\s*=\s*\"([^\"]*)\"")
HELPER_CALL = re.compile(r"^(\w+)\(")
# The rows the registries build (plant/vessel_type.hpp, guidance/path_params.hpp).
VESSEL_MODELS = re.compile(r"detail::vessel_model_field<I>\(\)\s*\.\.\.")
PATH_MODELS = re.compile(r"EmbeddedFields<PathParams,\s*typename\s+Paths::At<I>::Params>\s*\{")
# The same two tables written once (core/part_section.hpp): part_section_fields<S>(type_doc) is
# the row choice<all_parts<List>, &S::type>(type_doc), then the registry's rows.
PART_SECTION = re.compile(r"\bpart_section_fields<(\w+)>\(")
PART_SECTION_TYPE_ROW = "choice<all_parts<List>, &Section::type>(type_doc)"
# The wrapper those two tables put around their rows: a lambda over the registry's indices.
WRAPPERS = (
    re.compile(r"return\s*\[&\]<std::size_t\.\.\.\s*I>\(std::index_sequence<I\.\.\.>\)\s*\{"),
    re.compile(r"\(std::make_index_sequence<\w+::size>\{\}\)"),
    re.compile(r"return\s+std::tuple\s*\{"),
    # A table that appends rows to a helper's (PathParams: part_section_fields, then embed<>).
    re.compile(r"\bstd::tuple_cat\b"),
    re.compile(r"\bstd::tuple\s*\{"),
    re.compile(r"\breturn\b"),
)


class ScanError(Exception):
    pass


def blank_comments(text):
    """`text` with comments replaced by spaces (newlines kept), strings untouched."""
    out = list(text)
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == '"' or c == "'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            i = j + 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            for k in range(i, j):
                out[k] = " "
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            for k in range(i, j):
                if out[k] != "\n":
                    out[k] = " "
            i = j
        else:
            i += 1
    return "".join(out)


def closing(text, start, open_char, close_char):
    """The index just past the bracket that closes the one at `start` (strings skipped)."""
    depth, i = 0, start
    while i < len(text):
        c = text[i]
        if c == '"':
            i += 1
            while text[i] != '"':
                i += 2 if text[i] == "\\" else 1
        elif c == open_char:
            depth += 1
        elif c == close_char:
            depth -= 1
            if depth == 0:
                return i + 1
        i += 1
    raise ScanError(f"no closing {close_char!r}")


def split_top(text):
    """`text` split at the commas outside brackets and strings, each part stripped."""
    parts, depth, current, i = [], 0, [], 0
    while i < len(text):
        c = text[i]
        if c == '"':
            j = closing_quote(text, i)
            current.append(text[i:j])
            i = j
            continue
        if c in "<({[":
            depth += 1
        elif c in ">)}]":
            depth -= 1
        if c == "," and depth == 0:
            parts.append("".join(current).strip())
            current = []
        else:
            current.append(c)
        i += 1
    last = "".join(current).strip()
    if last:
        parts.append(last)
    return parts


def closing_quote(text, i):
    j = i + 1
    while text[j] != '"':
        j += 2 if text[j] == "\\" else 1
    return j + 1


def line_of(text, index):
    return text.count("\n", 0, index) + 1


def source_files(root):
    for top in ROOTS:
        for path in sorted((root / top).rglob("*")):
            if path.is_file() and path.suffix in SUFFIXES:
                yield path


def number_infos(files):
    """Every `static constexpr NumberInfo name{.key = "..."` as {(struct, name): key}; the struct
    is the innermost `struct X {` before it (good enough for the few there are). And every
    `constexpr NumberInfo name(std::string_view doc) noexcept { return {.key = "..."` as
    {("", name): key}: a helper whose rows all have that key."""
    infos = {}
    for path, text in files.items():
        for m in INFO_HELPER.finditer(text):
            infos[("", m.group(1))] = m.group(2)
        for m in re.finditer(r"static\s+constexpr\s+NumberInfo\s+(\w+)\s*\{\s*\.key\s*=\s*\"([^\"]*)\"", text):
            owners = re.findall(r"\bstruct\s+(\w+)\s*\{", text[: m.start()])
            if not owners:
                raise ScanError(f"{path}:{line_of(text, m.start())}: NumberInfo {m.group(1)} outside a struct")
            infos[(owners[-1], m.group(1))] = m.group(2)
    return infos


def member_type(files, struct, member, where):
    """The declared type of `struct`::`member` (a plain `Type member;` or `Type member{...}`)."""
    for text in files.values():
        for m in re.finditer(r"\bstruct\s+" + struct + r"\b[^;{]*\{", text):
            body = text[m.end() - 1 : closing(text, m.end() - 1, "{", "}")]
            d = re.search(r"(?:^|[;{}\n])\s*([A-Za-z_][\w:]*)\s+" + member + r"\s*[{;=]", body)
            if d:
                return d.group(1).split("::")[-1]
    raise ScanError(f"{where}: cannot find the type of {struct}::{member}")


def parse_row(kind, template_args, call_args, infos, where):
    """(members, key) of one row; key None for embed<>."""
    args = split_top(template_args)
    if kind == "choice":
        if len(args) < 2:
            raise ScanError(f"{where}: choice<> needs the values and a member")
        args = args[1:]
    members = []
    for arg in args:
        m = MEMBER.match(arg)
        if not m:
            raise ScanError(f"{where}: cannot read the member pointer {arg!r} of {kind}<>")
        members.append((m.group(1), m.group(2)))
    if not members:
        raise ScanError(f"{where}: {kind}<> names no member")
    call = split_top(call_args)
    if kind == "embed":
        if call:
            raise ScanError(f"{where}: embed<>() takes no arguments")
        return members, None
    if not call:
        raise ScanError(f"{where}: {kind}<>() without its description")
    first = call[0]
    m = KEY.match(first)
    if m:
        if m.group(1) == "_".join(name for _, name in members):
            raise ScanError(f"{where}: {kind}<> states the key {m.group(1)!r} that its member gives "
                            "(write no .key: number<>() and the others derive it, core/fields.hpp)")
        return members, m.group(1)
    if first.startswith("{"):
        # No key stated: the C++ derives it from the members (detail::member_key), so the rule holds.
        return members, "_".join(name for _, name in members)
    m = INFO_NAME.match(first)
    if m and (m.group(1), m.group(2)) in infos:
        return members, infos[(m.group(1), m.group(2))]
    m = HELPER_CALL.match(first)
    if m and ("", m.group(1)) in infos and len(call) == 1:
        return members, infos[("", m.group(1))]
    raise ScanError(f"{where}: cannot read the key of {kind}<> from {first[:60]!r} "
                    "(a {.key = \"...\"} literal, a NumberInfo constant of a struct or a NumberInfo helper)")


def scan(root):
    """{struct: [row]} for every table, row = dict(kind, members, key, where); the registry
    rows as dict(kind='registry', ...). Raises ScanError on anything it cannot read."""
    files = {path: blank_comments(path.read_text(encoding="utf-8")) for path in source_files(root)}
    infos = number_infos(files)
    tables = {}
    for path, text in files.items():
        rel = path.relative_to(root)
        starts = [m.start() for m in ANY_TABLE.finditer(text)]
        definitions = list(TABLE.finditer(text))
        uses = [s for s in starts if not any(d.start() <= s < d.end() for d in definitions)]
        for s in uses:
            # A call `fields(std::type_identity<S>{})` (core/fields.hpp) is not a table.
            if not re.match(r"fields\(\s*std::type_identity<\w+>\{\}\)", text[s:]):
                raise ScanError(f"{rel}:{line_of(text, s)}: a field table this check cannot read")
        for d in definitions:
            struct = d.group(1)
            body_start = d.end() - 1
            body_end = closing(text, body_start, "{", "}")
            body = text[body_start + 1 : body_end - 1]
            offset = body_start + 1
            rows, spans = [], []
            for m in ROW.finditer(body):
                kind = m.group(1)
                where = f"{rel}:{line_of(text, offset + m.start())}"
                t_end = closing(body, m.end() - 1, "<", ">")
                template_args = body[m.end() : t_end - 1]
                if t_end >= len(body) or body[t_end] != "(":
                    raise ScanError(f"{where}: {kind}<...> not followed by its arguments")
                c_end = closing(body, t_end, "(", ")")
                members, key = parse_row(kind, template_args, body[t_end + 1 : c_end - 1], infos, where)
                if members[0][0] != struct:
                    raise ScanError(f"{where}: a row of {members[0][0]} in the table of {struct}")
                row = {"kind": kind, "members": [name for _, name in members], "key": key, "where": where,
                       "_at": m.start()}
                if kind == "embed":
                    row["type"] = member_type(files, members[-1][0], members[-1][1], where)
                rows.append(row)
                spans.append((m.start(), c_end))
            for pattern in (VESSEL_MODELS, PATH_MODELS):
                for m in pattern.finditer(body):
                    end = m.end() if pattern is VESSEL_MODELS else closing(body, m.end() - 1, "{", "}")
                    if pattern is PATH_MODELS:
                        if not body.startswith("...", end):
                            raise ScanError(f"{rel}: the paths' EmbeddedFields row without its '...'")
                        end += 3
                    rows.append({"kind": "registry", "members": [], "key": None,
                                 "where": f"{rel}:{line_of(text, offset + m.start())}", "_at": m.start()})
                    spans.append((m.start(), end))
            for m in PART_SECTION.finditer(body):
                where = f"{rel}:{line_of(text, offset + m.start())}"
                if m.group(1) != struct:
                    raise ScanError(f"{where}: part_section_fields<{m.group(1)}> in the table of {struct}")
                helper = root / "include/trackline/core/part_section.hpp"
                if not helper.is_file() or PART_SECTION_TYPE_ROW not in helper.read_text(encoding="utf-8"):
                    raise ScanError(f"{where}: part_section_fields no longer builds the row "
                                    f"{PART_SECTION_TYPE_ROW} (core/part_section.hpp): teach this check its rows")
                c_end = closing(body, m.end() - 1, "(", ")")
                call = split_top(body[m.end() : c_end - 1])
                key = KEY.match(call[0]) if len(call) == 1 else None
                if not key:
                    raise ScanError(f"{where}: cannot read the key of part_section_fields<>()")
                rows.append({"kind": "choice", "members": ["type"], "key": key.group(1), "where": where, "_at": m.start()})
                rows.append({"kind": "registry", "members": [], "key": None, "where": where, "_at": m.start()})
                spans.append((m.start(), c_end))
            # Rows in the order the table gives them (tuple_cat appends an embed<> after the
            # part section's rows, which the scans above find last).
            rows.sort(key=lambda row: row.pop("_at"))
            residue = list(body)
            for start, end in spans:
                for k in range(start, end):
                    residue[k] = " "
            rest = "".join(residue)
            for wrapper in WRAPPERS:
                rest = wrapper.sub(" ", rest)
            leftover = re.sub(r"[\s{}(),;]", "", rest)
            if leftover:
                raise ScanError(f"{rel}:{line_of(text, body_start)}: the table of {struct} holds something "
                                f"this check cannot read: {leftover[:80]!r}")
            if struct in tables:
                raise ScanError(f"{rel}: a second table of {struct}")
            if not rows:
                raise ScanError(f"{rel}:{line_of(text, body_start)}: the table of {struct} has no rows")
            tables[struct] = rows
    return tables, files


def vessel_sections(files):
    """[(where, name, section key)] of every class with a `name` and a FieldDoc `section`."""
    found = []
    for path, text in files.items():
        for m in re.finditer(r"static\s+constexpr\s+FieldDoc\s+section\s*\{([^}]*)\}", text):
            before = text[: m.start()]
            names = re.findall(r"static\s+constexpr\s+std::string_view\s+name\s*=\s*\"([^\"]*)\"", before)
            key = re.match(r'\s*(?:\.key\s*=\s*"([^"]*)")?', m.group(1)).group(1) or ""
            if not names:
                raise ScanError(f"{path}:{line_of(text, m.start())}: a section without the class's name before it")
            found.append((f"{path}:{line_of(text, m.start())}", names[-1], key))
    return found


def problems(tables, files):
    out = []
    for struct, rows in tables.items():
        for row in rows:
            if row["key"] is None:
                continue
            members = row["members"]
            allowed = {members[-1], "_".join(members)}
            if row["key"] not in allowed:
                out.append(f"{row['where']}: {struct}::{'.'.join(members)} has the key {row['key']!r}: "
                           f"rename the member to the key (or, nested, to the path joined by '_')")
    for where, name, key in vessel_sections(files):
        if key and key != name.replace("-", "_"):
            out.append(f"{where}: the section key {key!r} of vessel {name!r} is not its name with '_' for '-'")
    return out


def tables(root):
    """{struct: [row]} of the tree at `root`, row a dict: kind, members (the member path), key
    (None for embed<> and the registries' rows), type (embed<> only), where."""
    found, _ = scan(pathlib.Path(root))
    return found


def keys_of(found, struct):
    """The keys at `struct`'s level in file order, embedded structs' spliced in (as the scenario
    reader and the Python classes see them); None when a registry's rows are among them (their
    keys are the registered parts', which this check does not read)."""
    keys = []
    for row in found[struct]:
        if row["kind"] == "registry":
            return None
        if row["kind"] == "embed":
            inner = keys_of(found, row["type"])
            if inner is None:
                return None
            keys += inner
        else:
            keys.append(row["key"])
    return keys


# Small tables the check must refuse, each with the words its refusal says: a mismatch, and
# rows and tables it cannot read (so that an unreadable row never passes as "no mismatch").
SELF_TEST = {
    "mismatch": ('number<&S::gain>({.key = "k", .unit = "1/m"})', "has the key 'k'"),
    "key stated that the member gives": ('number<&S::k>({.key = "k", .unit = "1/m"})', "states the key 'k'"),
    "nested mismatch": ('number<&S::sold, &T::time_constant>({.key = "sold_tc"})', "has the key 'sold_tc'"),
    "key from a function": ("number<&S::k>(info_of_k())", "cannot read the key"),
    "helper of another key": ('number<&S::k>(seed_info("doc"))', "has the key 'seed'"),
    "unknown NumberInfo": ("number<&S::k>(S::k_info)", "cannot read the key"),
    "row of another struct": ('number<&T::k>({.unit = "m"})', "in the table of S"),
    "member not a pointer": ('number<k>({.unit = "m"})', "cannot read the member pointer"),
    "stray row": ('number<&S::k>({.unit = "m"}), make_row<S>()', "cannot read"),
    "embed with arguments": ('embed<&S::inner>({.unit = "m"})', "takes no arguments"),
}


def self_test():
    """True when every table of SELF_TEST is refused with its words."""
    import tempfile

    ok = True
    for name, (rows, words) in SELF_TEST.items():
        with tempfile.TemporaryDirectory() as tmp:
            header = pathlib.Path(tmp) / "include" / "s.hpp"
            header.parent.mkdir()
            header.write_text("struct S { double k; };\n"
                              "constexpr NumberInfo seed_info(std::string_view doc) noexcept {\n"
                              "  return {.key = \"seed\", .doc = doc};\n}\n"
                              "[[nodiscard]] constexpr auto fields(std::type_identity<S>) noexcept {\n"
                              f"  return std::tuple{{{rows}}};\n}}\n", encoding="utf-8")
            try:
                found, files = scan(pathlib.Path(tmp))
                said = "; ".join(problems(found, files))
            except ScanError as e:
                said = str(e)
            if words not in said:
                print(f"check_field_names: self-test {name!r}: expected a refusal saying {words!r}, got {said!r}",
                      file=sys.stderr)
                ok = False
    return ok


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    root = pathlib.Path(argv[1])
    if not self_test():
        return 1
    try:
        found, files = scan(root)
        bad = problems(found, files)
    except ScanError as e:
        print(f"check_field_names: {e}", file=sys.stderr)
        return 1
    rows = sum(len(r) for r in found.values())
    keyed = sum(1 for r in found.values() for row in r if row["key"] is not None)
    for line in bad:
        print(line, file=sys.stderr)
    print(f"check_field_names: {len(found)} tables, {rows} rows ({keyed} keyed), {len(bad)} mismatches")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
