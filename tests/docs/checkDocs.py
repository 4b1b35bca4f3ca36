#!/usr/bin/env python3
"""The checks that keep the documentation true to the code (ctest label `docs`).

    checkDocs.py PROJECT_DIR help-pages BIN_DIR   every option of each application's -help is on
                                                  docs/user/<app>.md, and every option there is in -help
    checkDocs.py PROJECT_DIR keywords             every keyword the code reads from a dictionary is
                                                  in docs/user/case-format.md
    checkDocs.py PROJECT_DIR citations            no file cites a document outside the repository,
                                                  and the sections cited of the project's pages exist
    checkDocs.py PROJECT_DIR links                the relative links of README.md and docs/ resolve,
                                                  anchors included
    checkDocs.py PROJECT_DIR readme-size          README.md is at most 15,000 bytes

Each prints one line per problem and exits 1 when there is one, 0 otherwise.
"""

import os
import re
import subprocess
import sys
import unicodedata

APPLICATIONS = ["packGenerator", "baseGlue", "wetFlowSolver", "layerProfile", "steadyState", "forcePdf", "decomposeCase",
                "reconstructCase", "caseDict", "parameterStudy"]
PAGE_SECTIONS = ["Synopsis", "Options", "Outputs", "Exit status", "Example"]
README_LIMIT = 15000

# The project's pages that code comments cite by name, and where they are.
PAGES = {"physics.md": "docs/physics.md", "case-format.md": "docs/user/case-format.md",
         "architecture.md": "docs/developer/architecture.md"}


def tracked_files(project):
    """The files of the project: git's list where there is one, else every file outside builds."""
    try:
        out = subprocess.run(["git", "-C", project, "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                             check=True, capture_output=True).stdout.decode()
        return sorted(f for f in out.split("\0") if f and os.path.isfile(os.path.join(project, f)))
    except (OSError, subprocess.CalledProcessError):
        files = []
        for root, dirs, names in os.walk(project):
            dirs[:] = [d for d in dirs if not d.startswith(".") and not d.startswith("build") and d not in ("bin", "run")]
            files += [os.path.relpath(os.path.join(root, n), project) for n in names]
        return sorted(files)


def read_text(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError:
        return None
    if b"\0" in data[:8192]:
        return None  # binary
    return data.decode("utf-8", errors="replace")


def section(text, title):
    """The body of the `## title` section of a Markdown page ('' if absent)."""
    match = re.search(r"^## " + re.escape(title) + r"\s*$(.*?)(?=^## |\Z)", text, flags=re.M | re.S)
    return match.group(1) if match else ""


def help_pages(project, bin_dir):
    problems = []
    for app in APPLICATIONS:
        exe = os.path.join(bin_dir, app)
        try:
            out = subprocess.run([exe, "-help"], capture_output=True, text=True, timeout=60)
        except OSError as e:
            problems.append("%s: cannot run -help (%s)" % (app, e))
            continue
        if out.returncode != 0:
            problems.append("%s -help: exit status %d" % (app, out.returncode))
        options_text = out.stdout.split("Options:", 1)[-1]
        options = re.findall(r"^\s+(-[A-Za-z][A-Za-z0-9]*)", options_text, flags=re.M)
        if not options:
            problems.append("%s -help lists no options" % app)
        page_path = os.path.join(project, "docs", "user", app + ".md")
        page = read_text(page_path)
        if page is None:
            problems.append("docs/user/%s.md: missing" % app)
            continue
        for title in PAGE_SECTIONS:
            if not re.search(r"^## " + re.escape(title) + r"\s*$", page, flags=re.M):
                problems.append("docs/user/%s.md: no '## %s' section" % (app, title))
        documented = set(re.findall(r"^\|\s*`(-[A-Za-z][A-Za-z0-9]*)", section(page, "Options"), flags=re.M))
        synopsis = section(page, "Synopsis")
        for option in options:
            if option not in documented:
                problems.append("docs/user/%s.md: option %s of '%s -help' is not in its Options table" % (app, option, app))
            if option != "-help" and not re.search(re.escape(option) + r"(?![A-Za-z0-9])", synopsis):
                problems.append("docs/user/%s.md: option %s is not in its Synopsis" % (app, option))
        for option in sorted(documented - set(options)):
            problems.append("docs/user/%s.md: option %s is documented but '%s -help' does not list it" % (app, option, app))
    return problems


ACCESSORS = ("scalar|scalarOr|integer|integerOr|boolean|booleanOr|word|wordOr|choice|choiceOr|vector|vectorOr|"
             "scalarList|scalarListOr|subDict|found|isSubDict|valueText|lineOf")


def keywords_read(project):
    """keyword -> the first source file that reads it (a Dictionary accessor with a literal key)."""
    found = {}
    pattern = re.compile(r"\b(?:" + ACCESSORS + r")\(\s*\"([A-Za-z_][A-Za-z0-9_]*)\"")
    for rel in tracked_files(project):
        if not (rel.startswith("libs/") or rel.startswith("applications/")) or not rel.endswith((".cpp", ".hpp")):
            continue
        if rel.startswith("libs/caseio/"):
            continue  # the parser itself reads no case keyword
        text = read_text(os.path.join(project, rel)) or ""
        for key in pattern.findall(text):
            found.setdefault(key, rel)
    return found


def keywords(project):
    page = read_text(os.path.join(project, "docs", "user", "case-format.md"))
    if page is None:
        return ["docs/user/case-format.md: missing"]
    read = keywords_read(project)
    if len(read) < 20:
        return ["found only %d keywords read by the code: the accessor pattern no longer matches" % len(read)]
    listed = set(re.findall(r"`([A-Za-z_][A-Za-z0-9_]*)`", page))
    return ["docs/user/case-format.md: keyword '%s' (read in %s) is not listed" % (k, f)
            for k, f in sorted(read.items()) if k not in listed]


def flat(text):
    """Words only: comment markers at line starts dropped, whitespace collapsed, lower case."""
    text = re.sub(r"^\s*(///|//|#)", " ", text, flags=re.M)
    return " ".join(text.split()).lower()


def headings(text):
    return [re.sub(r"^#+\s*", "", h).strip() for h in re.findall(r"^#{1,6} .*$", text, flags=re.M)]


def strip_markdown_links(text):
    """The text without the targets of Markdown links, which the links check resolves."""
    return re.sub(r"\]\([^)\s]*\)", "]()", text)


# Files whose citation is left to the work that owns them (the robustness scripts, changed on a
# branch of their own at the same time): noted, not failed. Remove an entry once its file cites
# docs/physics.md.
PENDING = set()


def recorded_output(rel):
    """Results kept as the programs wrote them (tables, logs): not rewritten when a citation moves."""
    return re.match(r"(docs/studies/[^/]+/data/|etc/benchmark/results/|etc/results/)", rel) is not None


def citations(project):
    problems = []
    files = tracked_files(project)
    # The design folder above the repository, spelt in pieces so that this file does not cite it.
    folder = "sha" + "red"
    outside = re.compile(r"\.\./%s/|%s/design/|%s/reference/" % (folder, folder, folder))
    bare = re.compile(r"(?<![A-Za-z0-9_/.-])(" + "|".join(re.escape(p) for p in PAGES) + r")")
    cited = re.compile(r"docs/[A-Za-z0-9_./-]*[A-Za-z0-9_-]\.md")
    page_text = {}
    for name, rel in PAGES.items():
        page_text[rel] = read_text(os.path.join(project, rel))
        if page_text[rel] is None:
            problems.append("%s: missing (cited as the project's %s)" % (rel, name))
    this = os.path.relpath(os.path.abspath(__file__), os.path.abspath(project))
    for rel in sorted(PENDING - set(files)):
        problems.append("%s: listed in PENDING but not in the project: remove the entry" % rel)
    for rel in files:
        if rel == this:
            continue
        text = read_text(os.path.join(project, rel))
        if text is None:
            continue
        for n, line in enumerate(text.splitlines(), 1):
            if outside.search(line):
                problems.append("%s:%d: cites a file outside the repository: %s" % (rel, n, line.strip()[:120]))
        if recorded_output(rel):
            continue  # what a program printed then stays as it was printed
        plain = strip_markdown_links(text) if rel.endswith(".md") else text
        for n, line in enumerate(plain.splitlines(), 1):
            for m in bare.finditer(line):
                if rel in PENDING:
                    print("note: %s:%d: '%s' without its folder (left to its owner): cite %s" % (rel, n, m.group(1), PAGES[m.group(1)]))
                    continue
                problems.append("%s:%d: '%s' without its folder: cite %s" % (rel, n, m.group(1), PAGES[m.group(1)]))
            for m in cited.finditer(line):
                target = m.group(0)
                if not os.path.isfile(os.path.join(project, target)):
                    problems.append("%s:%d: cites %s, which is not in the repository" % (rel, n, target))
        problems += cited_sections(rel, plain, page_text, project)
    return problems


def cited_sections(rel, text, page_text, project):
    """The sections cited after docs/physics.md by number, and after any docs/...md by quoted name,
    exist as headings there; the words quoted after `PAGE:` are on the page."""
    problems = []
    physics = page_text.get("docs/physics.md")
    for m in re.finditer(r"docs/physics\.md(?:,|\s+sections?|\s*§)?\s+(\d+[0-9a-z.]*)", text):
        number = m.group(1).rstrip(".")
        if physics is not None and not any(re.match(re.escape(number) + r"\.?\s", h) for h in headings(physics)):
            line = text.count("\n", 0, m.start()) + 1
            problems.append("%s:%d: docs/physics.md has no section %s" % (rel, line, number))
    # `PAGE, "Name"` or `PAGE "Name"` cites a section; `PAGE: "words"` quotes the page.
    for m in re.finditer(r"(docs/[A-Za-z0-9_./-]*[A-Za-z0-9_-]\.md)(,|:)?\s+(?:(?://+|#)\s*)?\"([^\"]+)\"", text):
        page, quote, name = m.group(1), m.group(2) == ":", m.group(3)
        target = page_text.get(page)
        if target is None:
            target = read_text(os.path.join(project, page))
        if target is None:
            continue  # reported as a missing page
        line = text.count("\n", 0, m.start()) + 1
        if quote and flat(name) not in flat(target):
            problems.append("%s:%d: %s does not say \"%s\"" % (rel, line, page, flat(name)))
        elif not quote and not any(flat(name) in flat(h) for h in headings(target)):
            problems.append("%s:%d: %s has no section \"%s\"" % (rel, line, page, flat(name)))
    return problems


def slug(heading):
    """The anchor a code forge (GitHub's rule) gives a heading."""
    text = re.sub(r"`|\*\*|__", "", heading.strip().lower())
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    kept = "".join(c for c in text if c in " -_" or unicodedata.category(c)[0] in "LNM" or unicodedata.category(c) == "Pc")
    return kept.replace(" ", "-")


def anchors(text):
    seen = {}
    result = set()
    for h in headings(re.sub(r"^```.*?^```", "", text, flags=re.M | re.S)):
        s = slug(h)
        if s in seen:
            seen[s] += 1
            result.add("%s-%d" % (s, seen[s]))
        else:
            seen[s] = 0
            result.add(s)
    return result


def links(project):
    problems = []
    pages = [f for f in tracked_files(project) if f == "README.md" or (f.startswith("docs/") and f.endswith(".md"))]
    if not any(p.startswith("docs/") for p in pages):
        return ["no Markdown page under docs/"]
    for rel in pages:
        text = read_text(os.path.join(project, rel)) or ""
        prose = re.sub(r"^```.*?^```", "", text, flags=re.M | re.S)
        prose = re.sub(r"`[^`\n]*`", "", prose)
        for m in re.finditer(r"\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)", prose):
            target = m.group(1)
            if re.match(r"^[a-z]+:", target):
                continue  # https:, mailto:
            path, _, anchor = target.partition("#")
            full = os.path.normpath(os.path.join(project, os.path.dirname(rel), path)) if path else os.path.join(project, rel)
            line = text.count("\n", 0, text.find(m.group(0))) + 1
            if not os.path.exists(full):
                problems.append("%s:%d: link to %s: no such file" % (rel, line, target))
                continue
            if os.path.relpath(full, project).split(os.sep)[0] == "..":
                problems.append("%s:%d: link to %s leaves the repository" % (rel, line, target))
            if anchor and full.endswith(".md"):
                if anchor not in anchors(read_text(full) or ""):
                    problems.append("%s:%d: link to %s: no heading with anchor #%s" % (rel, line, target, anchor))
    return problems


def readme_size(project):
    size = os.path.getsize(os.path.join(project, "README.md"))
    return [] if size <= README_LIMIT else ["README.md: %d bytes, more than %d" % (size, README_LIMIT)]


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    project, check = argv[1], argv[2]
    if check == "help-pages":
        problems = help_pages(project, argv[3])
    elif check == "keywords":
        problems = keywords(project)
    elif check == "citations":
        problems = citations(project)
    elif check == "links":
        problems = links(project)
    elif check == "readme-size":
        problems = readme_size(project)
    else:
        sys.stderr.write("checkDocs.py: unknown check '%s'\n" % check)
        return 2
    for p in problems:
        print("FAIL: " + p)
    if not problems:
        print("ok - " + check)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
