#!/usr/bin/python3
"""Tests of scripts/docs/mission_format.py, the generator of the README's mission-format section.

Reference values come from schemas/mission.schema.json itself, walked here independently of the
generator: every key of every mapping the schema describes must appear as a row of the table
headed by (or listing) its parent's path, and every default and unit list must be shown. The
schema extensions below (object alternatives of a oneOf, a list-or-string `vary`, a keyword the
generator does not know) are the shapes the contract announces for later keys. --check is run on
stale copies of a README, where it must fail and name the command that regenerates the section.
Nothing here is numeric, so there are no tolerances.

    test_mission_format.py SOURCE_DIR
"""

import copy
import io
import json
import os
import re
import sys
import tempfile
import unittest
from contextlib import redirect_stderr, redirect_stdout

SOURCE = os.path.abspath(sys.argv.pop(1)) if len(sys.argv) > 1 else \
    os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(SOURCE, "scripts", "docs"))
import mission_format  # noqa: E402

SCHEMA_PATH = os.path.join(SOURCE, "schemas", "mission.schema.json")


def load_schema():
    with open(SCHEMA_PATH, encoding="utf-8") as f:
        return json.load(f)


def deref(root, node):
    """$ref and single-allOf wrappers, followed to the schema that says what the value is."""
    for _ in range(50):
        if "$ref" in node:
            target = root
            for part in node["$ref"][2:].split("/"):
                target = target[part]
            node = target
        elif len(node.get("allOf", [])) == 1:
            node = node["allOf"][0]
        else:
            return node
    raise AssertionError("reference cycle")


def expected_rows(root):
    """{(parent path, key)} for every key of every mapping reachable from the top."""
    rows = set()

    def visit(node, path, depth=0):
        node = deref(root, node)
        if depth > 20:
            return
        for key, child in node.get("properties", {}).items():
            rows.add((path, key))
            visit(child, f"{path}.{key}" if path else key, depth + 1)
        extra = node.get("additionalProperties")
        if isinstance(extra, dict):
            visit(extra, f"{path}.<stage id>", depth + 1)
        if isinstance(node.get("items"), dict):
            visit(node["items"], path + "[]", depth + 1)
        for alternative in node.get("oneOf", []) + node.get("anyOf", []):
            if set(alternative) != {"required"}:
                visit(alternative, path, depth + 1)

    visit(root, "")
    return rows


def tables(markdown):
    """{path: set of keys} from the rendered section: a table's heading path and its
    'Also at' paths each get the table's keys."""
    result = {}
    for block in re.split(r"\n(?=<a name=)", markdown):
        heading = re.search(r"^### (.*)$", block, re.MULTILINE)
        if not heading:
            continue
        title = heading.group(1)
        paths = [] if title.startswith("Top level") else re.findall(r"^`([^`]+)`", title)
        if title.startswith("Top level"):
            paths = [""]
        also = re.search(r"^Also at (.*)\.$", block, re.MULTILINE)
        if also:
            paths += re.findall(r"`([^`]+)`", also.group(1))
        keys = set(re.findall(r"^\| `([^`]+)` \|", block, re.MULTILINE))
        for path in paths:
            result.setdefault(path, set()).update(keys)
    return result


class RendersTheShippedSchema(unittest.TestCase):
    def setUp(self):
        self.schema = load_schema()
        self.markdown = mission_format.render(self.schema)
        self.tables = tables(self.markdown)

    def test_every_key_has_a_row_under_its_parents_path(self):
        missing = sorted(f"{path}.{key}" if path else key
                         for path, key in expected_rows(self.schema)
                         if key not in self.tables.get(path, set()))
        self.assertEqual(missing, [], "keys of the schema without a row in the README's tables")

    def test_required_keys_are_marked_and_defaults_shown(self):
        stage = self.schema["definitions"]["stage"]
        for key in stage["required"]:
            self.assertRegex(self.markdown, rf"\| `{key}` \|[^\n]*\| \*\*required\*\* \|")
        self.assertIn("| `max_iterations` | integer, 1 to 1000 | default `50` |", self.markdown)
        self.assertIn("default `3.986012e14` m^3/s^2", self.markdown)

    def test_quantities_show_kind_and_units(self):
        self.assertIn("| `duration` | time: `s`, `min` | **required** |", self.markdown)
        self.assertIn("| mass | `kg` | `kg`, `g`, `t`, `lb` |", self.markdown)

    def test_pipes_in_patterns_are_escaped_for_tables(self):
        vary_row = next(line for line in self.markdown.splitlines()
                        if line.startswith("| `vary` |"))
        self.assertEqual(len(re.findall(r"(?<!\\)\|", vary_row)), 5, vary_row)


class RendersWhatLaterKeysWillLookLike(unittest.TestCase):
    def setUp(self):
        self.schema = load_schema()
        extended = copy.deepcopy(self.schema)
        definitions = extended["definitions"]
        length = definitions["environment"]["properties"]["earth_radius"]
        definitions["exponential_atmosphere"] = {
            "type": "object", "additionalProperties": False, "required": ["model"],
            "properties": {"model": {"const": "exponential"}, "scale_height": length}}
        definitions["environment"]["properties"]["atmosphere"] = {
            "oneOf": [{"enum": ["rally6", "vacuum"]},
                      {"$ref": "#/definitions/exponential_atmosphere"}]}
        definitions["target"]["properties"]["vary"] = {
            "oneOf": [{"type": "string"}, {"type": "array", "items": {"type": "string"}}]}
        definitions["stage"]["properties"]["payload"] = {"type": "number", "if": {"x": 1}}
        self.markdown = mission_format.render(extended)

    def test_object_alternative_gets_its_own_table(self):
        self.assertIn("### `environment.atmosphere` (model: exponential)", self.markdown)
        self.assertIn("| `scale_height` | length: `m`, `km`, `ft`, `nmi` |", self.markdown)

    def test_string_or_list(self):
        self.assertIn("| `vary` | string; or list (each: string) |", self.markdown)

    def test_unknown_keyword_is_shown_verbatim(self):
        self.assertIn('`if`: `{"x": 1}`', self.markdown)


class Numbers(unittest.TestCase):
    def test_as_a_reader_types_them(self):
        cases = {50: "50", 0.001: "0.001", 1e-06: "1e-6", 398601200000000: "3.986012e14",
                 6378145: "6.378145e6", 2.5: "2.5", -0.0: "0"}
        for value, text in cases.items():
            self.assertEqual(mission_format.number(value), text, value)


class CheckAndWrite(unittest.TestCase):
    def run_main(self, *args):
        out, err = io.StringIO(), io.StringIO()
        with redirect_stdout(out), redirect_stderr(err):
            status = mission_format.main(list(args))
        return status, out.getvalue(), err.getvalue()

    def readme(self, folder, section):
        path = os.path.join(folder, "README.md")
        with open(path, "w", encoding="utf-8") as f:
            f.write("# x\n\n<!-- section:mission-format -->\n" + section +
                    "<!-- /section:mission-format -->\n\nafter\n")
        return path

    def test_stale_section_fails_and_names_the_command(self):
        with tempfile.TemporaryDirectory() as folder:
            readme = self.readme(folder, "old text\n")
            status, out, err = self.run_main("--check", "--readme", readme)
            self.assertEqual(status, 1)
            self.assertIn("/usr/bin/python3 scripts/docs/mission_format.py --write", err)
            self.assertIn("-old text", out)

    def test_write_then_check_passes_and_keeps_the_rest(self):
        with tempfile.TemporaryDirectory() as folder:
            readme = self.readme(folder, "")
            self.assertEqual(self.run_main("--write", "--readme", readme)[0], 0)
            self.assertEqual(self.run_main("--check", "--readme", readme)[0], 0)
            with open(readme, encoding="utf-8") as f:
                text = f.read()
            self.assertTrue(text.startswith("# x\n\n<!-- section:mission-format -->\n"))
            self.assertTrue(text.endswith("<!-- /section:mission-format -->\n\nafter\n"))

    def test_a_schema_change_is_caught(self):
        with tempfile.TemporaryDirectory() as folder:
            readme = self.readme(folder, "")
            self.run_main("--write", "--readme", readme)
            schema = load_schema()
            schema["definitions"]["stage"]["properties"]["new_key"] = {"type": "number"}
            changed = os.path.join(folder, "schema.json")
            with open(changed, "w", encoding="utf-8") as f:
                json.dump(schema, f)
            status, out, _ = self.run_main("--check", "--readme", readme, "--schema", changed)
            self.assertEqual(status, 1)
            self.assertIn("+| `new_key` | number | optional |", out)

    def test_missing_markers_are_an_error(self):
        with tempfile.TemporaryDirectory() as folder:
            readme = os.path.join(folder, "README.md")
            with open(readme, "w", encoding="utf-8") as f:
                f.write("# no markers\n")
            status, _, err = self.run_main("--check", "--readme", readme)
            self.assertEqual(status, 2)
            self.assertIn("<!-- section:mission-format -->", err)


if __name__ == "__main__":
    unittest.main(verbosity=1)
