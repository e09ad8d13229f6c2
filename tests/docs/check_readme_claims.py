#!/usr/bin/python3
"""Claims the docs make about files and the binary hold: check_readme_claims.py --root SOURCE_DIR --ascent ASCENT_BINARY

Reference: issue 25's audit of the README, which found a snippet said to come "from
delta-iii.yaml" with constraints the file does not contain, and a list of the packages a host
needs that left out two of the libraries the binary links. Checked, each yes/no:

- an excerpt: a ```yaml block right after `<!-- excerpt: PATH -->` quotes PATH. Each of its
  lines, with any `# comment` and the trailing blanks removed, is a line of PATH treated the same
  way, and they come in PATH's order (lines may be skipped between them: an excerpt shortens);
- the runtime packages: the Debian packages named in backticks on the line after
  `<!-- runtime-packages -->` up to the word "packages" are what a host needs to start the
  binary: each owns a shared library the binary itself links (its ELF NEEDED entries, resolved by
  ldd, owned per `dpkg -S`), and every package owning one is named, or is installed with a named
  one (a dependency, per `dpkg-query`'s Depends, followed through), or is libc6, libstdc++6 or
  libgcc-s1, which every Debian host has. (g++ links with --as-needed, so its binary NEEDs only
  the four named packages' libraries; clang's sanitizer build also NEEDs IPOPT's BLAS, LAPACK and
  MUMPS, which come with coinor-libipopt1v5.)

The files are README.md and docs/*.md. Exits 1 on any failure, listing them all.
"""

import glob
import os
import re
import subprocess
import sys

from docs_arguments import root_and_ascent

EXCERPT = re.compile(r"^<!-- excerpt: (\S+) -->$")
PACKAGES_MARKER = "<!-- runtime-packages -->"
EVERY_HOST = {"libc6", "libstdc++6", "libgcc-s1"}


def without_comment(line):
    return re.sub(r"\s+#.*$|^\s*#.*$", "", line).rstrip()


def check_excerpt(doc, line_number, block, quoted, failures):
    if not os.path.isfile(quoted):
        failures.append(f"{doc}:{line_number}: the excerpt's file {quoted} does not exist")
        return
    source = [without_comment(line) for line in open(quoted, encoding="utf-8").read().splitlines()]
    at = 0
    for line in block:
        wanted = without_comment(line)
        if not wanted:
            continue
        try:
            at = source.index(wanted, at) + 1
        except ValueError:
            failures.append(f"{doc}:{line_number}: the excerpt's line {wanted.strip()!r} is not in "
                            f"{os.path.basename(quoted)} (or not in its order)")
            return


def excerpts(doc, root, failures):
    lines = open(doc, encoding="utf-8").read().splitlines()
    found = 0
    for k, line in enumerate(lines):
        match = EXCERPT.match(line.strip())
        if not match:
            continue
        found += 1
        if k + 1 >= len(lines) or not lines[k + 1].startswith("```"):
            failures.append(f"{doc}:{k + 1}: an excerpt marker must stand right above a fence")
            continue
        end = k + 2
        while end < len(lines) and not lines[end].startswith("```"):
            end += 1
        check_excerpt(doc, k + 1, lines[k + 2:end], os.path.join(root, match.group(1)), failures)
    return found


def named_packages(doc):
    lines = open(doc, encoding="utf-8").read().splitlines()
    for k, line in enumerate(lines):
        if PACKAGES_MARKER in line:
            text = line.split(PACKAGES_MARKER, 1)[1]
            for rest in lines[k + 1:]:
                if not rest.strip():
                    break
                text += " " + rest
            text = re.split(r"\bpackages\b", text, maxsplit=1)[0]
            return set(re.findall(r"`([a-z0-9][a-z0-9.+-]+)`", text))
    return None


def linked_packages(ascent):
    needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]",
                        subprocess.run(["readelf", "-d", ascent], capture_output=True, text=True,
                                       check=True).stdout)
    resolved = {}
    for line in subprocess.run(["ldd", ascent], capture_output=True, text=True, check=True).stdout.splitlines():
        match = re.match(r"\s*(\S+) => (\S+)", line)
        if match:
            resolved[match.group(1)] = os.path.realpath(match.group(2))
    packages = set()
    for library in needed:
        path = resolved.get(library)
        if path is None:
            continue
        owner = subprocess.run(["dpkg", "-S", path], capture_output=True, text=True)
        if owner.returncode != 0:  # merged /usr: dpkg knows the /usr/lib spelling
            owner = subprocess.run(["dpkg", "-S", path.replace("/lib/", "/usr/lib/", 1)],
                                   capture_output=True, text=True)
        if owner.returncode == 0:
            packages.add(owner.stdout.split(":")[0].strip())
    return packages - EVERY_HOST


def installed_with(packages):
    """The packages apt installs with `packages`: their Depends, followed through."""
    seen, todo = set(), list(packages)
    while todo:
        package = todo.pop()
        if package in seen:
            continue
        seen.add(package)
        depends = subprocess.run(["dpkg-query", "-W", "-f=${Depends}", package], capture_output=True, text=True)
        for alternative in re.split(r"[,|]", depends.stdout):
            name = alternative.strip().split(" ")[0].split(":")[0]
            if name:
                todo.append(name)
    return seen


def main():
    root, ascent = root_and_ascent(__doc__)
    if ascent is None:
        return 1
    failures = []
    docs = [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    found = sum(excerpts(doc, root, failures) for doc in docs)
    named = None
    for doc in docs:
        named = named or named_packages(doc)
    if named is None:
        failures.append(f"no {PACKAGES_MARKER} list of the packages a host needs to run ascent")
    else:
        linked = linked_packages(ascent)
        if not named <= linked:
            failures.append(f"the runtime packages named {sorted(named - linked)} own no library the binary links")
        missing = linked - installed_with(named)
        if missing:
            failures.append(f"the binary links libraries of {sorted(missing)}, which no named runtime package "
                            f"brings (named: {sorted(named)})")
    for failure in failures:
        print(f"FAIL {failure}")
    print(f"{found} excerpts and the runtime package list checked, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
