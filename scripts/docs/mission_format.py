#!/usr/bin/python3
"""Render the mission file's reference from schemas/mission.schema.json, as markdown.

The schema is what `ascent schema` prints and what ascent validates against, so the README's
mission-format section is generated from it rather than written by hand: every key, with its
path, its type (for a quantity: its kind and the units it accepts), whether it is required or
its default, and its description.

    mission_format.py            print the section on stdout
    mission_format.py --write    replace the section in README.md (between the markers below)
    mission_format.py --check    exit 1, with a diff, when README.md's section differs

The section lies between the lines `<!-- section:mission-format -->` and
`<!-- /section:mission-format -->` of README.md. --schema and --readme choose other files.

The renderer understands the draft-7 keywords the schema uses (properties, required,
additionalProperties, propertyNames, items, $ref, allOf, oneOf, anyOf, enum, const, not,
pattern, the size and range limits); a keyword it does not know is shown verbatim beside the
key, so a schema change is never silently missing from the README.

Standard library only (json, re, difflib), so it runs under any python3.
"""

import argparse
import json
import os
import re
import sys

sys.dont_write_bytecode = True  # importing the helper beside this script leaves no __pycache__
import readme_section  # noqa: E402  (scripts/docs/readme_section.py)

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SECTION = "mission-format"
REGENERATE = "/usr/bin/python3 scripts/docs/mission_format.py --write"

# The kinds of quantity of the contract's units table (spec/interface.md), each with the SI
# unit a bare number is read in. The schema spells a quantity as a number or a string whose
# pattern ends in the accepted units; the kind is recognised by that set of units. A set not
# listed here is still rendered, with its units, as a quantity of an unnamed kind.
KINDS = [
    ("mass", "kg", ["kg", "g", "t", "lb"]),
    ("length", "m", ["m", "km", "ft", "nmi"]),
    ("time", "s", ["s", "min"]),
    ("force", "N", ["N", "kN", "lbf", "klbf"]),
    ("angle", "rad", ["rad", "deg"]),
    ("angular rate", "rad/s", ["rad/s", "deg/s"]),
    ("mass flow", "kg/s", ["kg/s", "lb/s"]),
    ("speed", "m/s", ["m/s", "km/s", "ft/s"]),
    ("pressure", "Pa", ["Pa", "kPa"]),
    ("density", "kg/m^3", ["kg/m^3"]),
    ("gravitational parameter", "m^3/s^2", ["m^3/s^2", "km^3/s^2"]),
    ("acceleration", "m/s^2", ["m/s^2", "g"]),
]
ALL_UNITS = {unit for _, _, units in KINDS for unit in units}

# Keywords rendered by this script, at the level of one value's schema.
ANNOTATIONS = {"description", "title", "default", "$comment", "examples", "$schema", "$id",
               "definitions"}
HANDLED = ANNOTATIONS | {
    "type", "properties", "required", "additionalProperties", "propertyNames", "items", "$ref",
    "allOf", "oneOf", "anyOf", "enum", "const", "not", "pattern", "minimum", "maximum",
    "exclusiveMinimum", "exclusiveMaximum", "minLength", "maxLength", "minItems", "maxItems",
    "additionalItems"}

UNIT_TAIL = re.compile(r" \?\((?P<units>[^()]*)\)\$$")


class SchemaError(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# Reading the schema


class Schema:
    def __init__(self, root):
        self.root = root

    def resolve(self, node):
        """Follow $ref, and a lone allOf [$ref] (the schema's way to give a $ref a description),
        to the schema that says what the value is."""
        seen = 0
        while True:
            if "$ref" in node:
                node = self.lookup(node["$ref"])
            elif list(node.get("allOf", [])) and len(node["allOf"]) == 1 and \
                    set(node) - ANNOTATIONS == {"allOf"}:
                node = node["allOf"][0]
            else:
                return node
            seen += 1
            if seen > 50:
                raise SchemaError("a $ref cycle")

    def lookup(self, ref):
        if not ref.startswith("#/"):
            raise SchemaError(f"$ref {ref}: only references inside the schema are rendered")
        node = self.root
        for part in ref[2:].split("/"):
            part = part.replace("~1", "/").replace("~0", "~")
            if not isinstance(node, dict) or part not in node:
                raise SchemaError(f"$ref {ref} does not exist")
            node = node[part]
        return node

    def ref_name(self, node):
        """The definition a (possibly wrapped) reference names, or None for an inline schema."""
        while True:
            if "$ref" in node:
                return node["$ref"].rsplit("/", 1)[-1]
            all_of = node.get("allOf", [])
            if len(all_of) == 1 and set(node) - ANNOTATIONS == {"allOf"}:
                node = all_of[0]
                continue
            return None


def is_object(node):
    return node.get("type") == "object" or "properties" in node


def is_map(node):
    """A mapping with free keys only (expect.stages): documented through its values."""
    return is_object(node) and not node.get("properties") and \
        isinstance(node.get("additionalProperties"), dict)


def quantity_units(node):
    """The units of a quantity schema (a number, or a string '<number> <unit>'), else None."""
    alternatives = node.get("oneOf") or node.get("anyOf")
    if not alternatives or len(alternatives) != 2 or set(node) - ANNOTATIONS - {"oneOf", "anyOf"}:
        return None
    number = [a for a in alternatives if a == {"type": "number"}]
    string = [a for a in alternatives if a.get("type") == "string" and "pattern" in a
              and set(a) == {"type", "pattern"}]
    if len(number) != 1 or len(string) != 1:
        return None
    match = UNIT_TAIL.search(string[0]["pattern"])
    if not match:
        return None
    return [unit.replace("\\", "") for unit in match["units"].split("|")]


def kind_of(units):
    """(kind name, SI unit) for a set of units; ('any', None) for every unit there is."""
    given = set(units)
    for name, si, kind_units in KINDS:
        if given == set(kind_units):
            return name, si
    if given == ALL_UNITS:
        return "any", None
    return None, units[0]


# ---------------------------------------------------------------------------------------------
# Formatting


def number(value):
    """A JSON number as a reader would type it: 50, 0.001, 1e-06 -> 1e-6, 398601200000000 ->
    3.986012e14 (the fewest digits that give the same double)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return json.dumps(value)
    x = float(value)
    if x.is_integer() and abs(x) < 1e6:
        return str(int(x))
    text = repr(x)
    if "e" not in text and abs(x) < 1e6:
        return text
    for digits in range(17):
        text = f"{x:.{digits}e}"
        if float(text) == x:
            break
    mantissa, _, exponent = text.partition("e")
    return f"{mantissa}e{int(exponent)}"


def code(text):
    return f"`{text}`"


def literal(value):
    if isinstance(value, str):
        return code(value)
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return code(number(value))
    return code(json.dumps(value))


def cell(text):
    """Table cells: one line, and a pipe escaped even inside code (GitHub's table rule)."""
    return " ".join(str(text).split()).replace("|", "\\|")


def anchor(path):
    slug = re.sub(r"[^a-z0-9]+", "-", path.lower()).strip("-")
    return "mission-" + (slug or "top")


# ---------------------------------------------------------------------------------------------
# Walking the schema: every object (a table) with the paths it appears at


class Table:
    def __init__(self, node, name):
        self.node = node
        self.name = name  # the definition's name, or None when inline
        self.paths = []
        self.label = None  # e.g. "model: exponential" for one alternative of a oneOf

    @property
    def path(self):
        return self.paths[0]

    def anchor(self):
        return anchor(self.path + ("-" + self.label if self.label else ""))

    def heading(self):
        first = code(self.path) if self.path else "Top level"
        if self.label:
            first += f" ({self.label})"
        return first


class Walker:
    def __init__(self, schema):
        self.schema = schema
        self.tables = []  # in order of first appearance
        self.by_node = {}
        self.stack = []
        self.units_seen = []  # (kind, si, units) in order of first appearance

    def table_for(self, node, name, path, label=None):
        key = id(node)
        table = self.by_node.get(key)
        if table is None:
            table = Table(node, name)
            table.label = label
            self.by_node[key] = table
            self.tables.append(table)
        if path not in table.paths:
            table.paths.append(path)
        return table

    def visit_object(self, node, name, path, label=None):
        if id(node) in self.stack:
            return self.by_node[id(node)]
        table = self.table_for(node, name, path, label)
        self.stack.append(id(node))
        for key, child in node.get("properties", {}).items():
            self.visit_value(child, join(path, key))
        extra = node.get("additionalProperties")
        if isinstance(extra, dict):
            self.visit_value(extra, join(path, self.map_key_name(node)))
        self.stack.pop()
        return table

    def visit_value(self, node, path):
        units = quantity_units(node)
        if units is not None:
            self.note_units(units)
            return
        name = self.schema.ref_name(node)
        target = self.schema.resolve(node)
        if is_map(target):
            self.visit_value(target["additionalProperties"], join(path, self.map_key_name(target)))
            return
        if is_object(target):
            self.visit_object(target, name, path)
            return
        if target.get("type") == "array" and isinstance(target.get("items"), dict):
            self.visit_value(target["items"], path + "[]")
            return
        for alternative in target.get("oneOf", []) + target.get("anyOf", []):
            alt_name = self.schema.ref_name(alternative)
            resolved = self.schema.resolve(alternative)
            if is_object(resolved):
                self.visit_object(resolved, alt_name, path, object_label(resolved, alt_name))
            else:
                self.visit_value(alternative, path)

    def note_units(self, units):
        kind, si = kind_of(units)
        if kind == "any":
            return
        entry = (kind, si, units)
        if entry not in self.units_seen:
            self.units_seen.append(entry)

    def map_key_name(self, node):
        """How a mapping's free key is written in paths: <stage id> when it is one."""
        names = node.get("propertyNames", {})
        stage_id = self.schema.root.get("definitions", {}).get("stage", {}) \
            .get("properties", {}).get("id", {})
        if names.get("pattern") and names.get("pattern") == stage_id.get("pattern"):
            return "<stage id>"
        return "<key>"


def join(path, key):
    return f"{path}.{key}" if path else key


def object_label(node, name):
    """What tells one object alternative from another: its constant key, or its name."""
    for key, child in node.get("properties", {}).items():
        if "const" in child:
            return f"{key}: {child['const']}"
        if isinstance(child.get("enum"), list) and len(child["enum"]) == 1:
            return f"{key}: {child['enum'][0]}"
    return node.get("title") or (name.replace("_", " ") if name else "a mapping")


# ---------------------------------------------------------------------------------------------
# Describing one value's type


class Describer:
    def __init__(self, walker):
        self.walker = walker
        self.schema = walker.schema

    def link(self, node):
        table = self.walker.by_node.get(id(node))
        if table is None:
            return "mapping"
        return f"mapping: [{table.heading()}](#{table.anchor()})"

    def describe(self, node):
        units = quantity_units(node)
        if units is not None:
            return self.quantity(units)
        target = self.schema.resolve(node)
        if is_object(target):
            return self.mapping(target)
        parts = []
        alternatives = target.get("oneOf") or target.get("anyOf")
        if alternatives and not (set(target) - ANNOTATIONS - {"oneOf", "anyOf"}):
            return "; or ".join(self.describe(a) for a in alternatives)
        if "enum" in target and len(target["enum"]) == 1:
            parts.append("exactly " + literal(target["enum"][0]))
        elif "enum" in target:
            parts.append("one of " + ", ".join(literal(v) for v in target["enum"]))
        elif "const" in target:
            parts.append("exactly " + literal(target["const"]))
        else:
            parts.append(self.base_type(target))
        parts.extend(self.limits(target))
        if isinstance(target.get("not"), dict):
            banned = target["not"]
            if list(banned) == ["enum"]:
                parts.append("not " + ", ".join(literal(v) for v in banned["enum"]))
            else:
                parts.append(f"not matching {code(json.dumps(banned))}")
        if alternatives:
            parts.append("and " + "; or ".join(self.describe(a) for a in alternatives))
        for keyword in sorted(set(target) - HANDLED):
            parts.append(f"{code(keyword)}: {code(json.dumps(target[keyword]))}")
        return ", ".join(p for p in parts if p)

    def quantity(self, units):
        kind, si = kind_of(units)
        if kind == "any":
            return "quantity, of the kind described"
        listed = ", ".join(code(u) for u in units)
        if kind is None:
            return f"quantity in {listed} (a bare number in {code(si)})"
        return f"{kind}: {listed}"

    def mapping(self, target):
        if is_map(target):
            key = self.walker.map_key_name(target)
            return f"mapping from each {code(key)} to a " \
                f"{self.describe(target['additionalProperties'])}"
        return self.link(target)

    def base_type(self, node):
        kind = node.get("type")
        if isinstance(kind, list):
            return " or ".join(self.base_type(dict(node, type=k)) for k in kind)
        if kind == "array":
            items = node.get("items")
            count = ""
            lo, hi = node.get("minItems"), node.get("maxItems")
            if lo is not None and lo == hi:
                count = f"{lo} "
            if isinstance(items, dict) and is_object(self.schema.resolve(items)) and \
                    not is_map(self.schema.resolve(items)) and not count:
                return "list of " + self.link(self.schema.resolve(items)).replace(
                    "mapping:", "mappings:", 1)
            if isinstance(items, list):  # a tuple: [time, angle]
                of = "[" + "; ".join(self.describe(item) for item in items) + "]"
                return f"list of {count}{of}" if count else f"list (each: {of})"
            of = self.describe(items) if isinstance(items, dict) else "anything"
            return f"list of {count}(each: {of})" if count else f"list (each: {of})"
        if kind == "string" and "pattern" in node:
            return "string matching " + code(node["pattern"])
        if kind in ("string", "number", "integer", "boolean", "null"):
            return {"number": "number", "integer": "integer", "string": "string",
                    "boolean": "true or false", "null": "null"}[kind]
        if kind is None:
            return "any value"
        return f"{kind}"

    def limits(self, node):
        out = []
        lo, hi = node.get("minimum"), node.get("maximum")
        show = (lambda v: str(int(v))) if node.get("type") == "integer" else number
        if lo is not None and hi is not None:
            out.append(f"{show(lo)} to {show(hi)}")
        elif lo is not None:
            out.append(f"at least {show(lo)}")
        elif hi is not None:
            out.append(f"at most {show(hi)}")
        if "exclusiveMinimum" in node:
            out.append(f"above {number(node['exclusiveMinimum'])}")
        if "exclusiveMaximum" in node:
            out.append(f"below {number(node['exclusiveMaximum'])}")
        if "minLength" in node:
            out.append(f"at least {node['minLength']} characters")
        if "maxLength" in node:
            out.append(f"at most {node['maxLength']} characters")
        if node.get("type") == "array":
            lo, hi = node.get("minItems"), node.get("maxItems")
            if lo is not None and lo != hi:
                out.append(f"at least {lo} item{'s' if lo != 1 else ''}")
            if hi is not None and lo != hi:
                out.append(f"at most {hi} items")
        return out


# ---------------------------------------------------------------------------------------------
# Rendering


def requirement(key, node, table_node):
    if key in table_node.get("required", []):
        return "**required**"
    for keyword, how in (("oneOf", "exactly one of"), ("anyOf", "at least one of")):
        groups = table_node.get(keyword, [])
        if groups and all(set(g) == {"required"} for g in groups):
            names = [name for g in groups for name in g["required"]]
            if key in names:
                return how + " " + ", ".join(code(n) for n in names)
    if "default" in node:
        default = node["default"]
        if isinstance(default, str) and default == "":
            return "default: empty"
        return "default " + literal(default) + default_unit(node)
    return "optional"


def default_unit(node):
    units = quantity_units(node)
    if units is None:
        return ""
    kind, si = kind_of(units)
    return f" {si}" if si else ""


def description(node, schema):
    text = node.get("description")
    if text is None:
        text = schema.resolve(node).get("description", "")
    return text


def render_table(table, describer, schema):
    lines = []
    node = table.node
    lines.append(f'<a name="{table.anchor()}"></a>')
    lines.append("")
    lines.append(f"### {table.heading()}")
    lines.append("")
    if len(table.paths) > 1:
        lines.append("Also at " + ", ".join(code(p) for p in table.paths[1:]) + ".")
        lines.append("")
    if node.get("description"):
        lines.append(" ".join(node["description"].split()))
        lines.append("")
    properties = node.get("properties", {})
    if properties:
        lines.append("| key | type | required / default | description |")
        lines.append("|---|---|---|---|")
        for key, child in properties.items():
            lines.append("| " + " | ".join(cell(c) for c in (
                code(key), describer.describe(child), requirement(key, child, node),
                description(child, schema))) + " |")
        lines.append("")
    extra = node.get("additionalProperties")
    notes = []
    if isinstance(extra, dict):
        key = describer.walker.map_key_name(node)
        notes.append(f"Any other key {code(key)} maps to {describer.describe(extra)}"
                     + (f"; keys match {code(node['propertyNames']['pattern'])}"
                        if "pattern" in node.get("propertyNames", {}) else "") + ".")
    elif extra is None and properties:
        notes.append("Other keys are allowed.")
    for keyword in sorted(set(node) - HANDLED - {"oneOf", "anyOf"}):
        notes.append(f"Also {code(keyword)}: {code(json.dumps(node[keyword]))}.")
    for keyword in ("oneOf", "anyOf"):
        groups = node.get(keyword, [])
        if groups and not all(set(g) == {"required"} for g in groups):
            notes.append(f"Also {code(keyword)}: {code(json.dumps(groups))}.")
    # Keys that exclude each other: allOf [{not: {required: [a, b]}}, ...].
    pairs = [g["not"]["required"] for g in node.get("allOf", [])
             if set(g) == {"not"} and isinstance(g["not"], dict) and set(g["not"]) == {"required"}]
    if pairs:
        notes.append("Not together: " + "; ".join(" and ".join(code(k) for k in keys) for keys in pairs) + ".")
    if notes:
        lines.extend(notes)
        lines.append("")
    return lines


def render(schema_root):
    schema = Schema(schema_root)
    walker = Walker(schema)
    walker.visit_object(schema_root, None, "")
    describer = Describer(walker)

    lines = [
        "<!-- Generated from schemas/mission.schema.json by scripts/docs/mission_format.py; "
        f"edit the schema, then run `{REGENERATE}`. -->",
        "",
        "A **quantity** is a bare number in the SI unit of its kind or a string "
        "`\"<number> <unit>\"` (the space is optional; units are case-sensitive). "
        "The kinds and units the schema accepts:",
        "",
        "| kind | bare number in | units |",
        "|---|---|---|",
    ]
    order = {name: k for k, (name, _, _) in enumerate(KINDS)}
    for kind, si, units in sorted(walker.units_seen, key=lambda e: order.get(e[0], len(order))):
        lines.append(f"| {kind or 'other'} | {cell(code(si))} | "
                     f"{cell(', '.join(code(u) for u in units))} |")
    lines.append("")
    lines.append("Each table is one mapping of the file, headed by its path (`stages[]` is "
                 "each item of the list `stages`).")
    lines.append("")
    for table in walker.tables:
        lines.extend(render_table(table, describer, schema))
    while lines and lines[-1] == "":
        lines.pop()
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------------
# The README


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--write", action="store_true", help="update the README's section")
    mode.add_argument("--check", action="store_true", help="fail when the README's section differs")
    parser.add_argument("--schema", default=os.path.join(REPO, "schemas", "mission.schema.json"))
    parser.add_argument("--readme", default=os.path.join(REPO, "README.md"))
    args = parser.parse_args(argv)

    try:
        with open(args.schema, encoding="utf-8") as f:
            section = render(json.load(f))
    except (OSError, ValueError, SchemaError) as error:
        print(f"mission_format.py: {args.schema}: {error}", file=sys.stderr)
        return 2
    if not (args.write or args.check):
        sys.stdout.write(section)
        return 0
    return readme_section.apply(args.readme, {SECTION: (section, "schemas/mission.schema.json")},
                                REGENERATE, args.check)


if __name__ == "__main__":
    sys.exit(main())
