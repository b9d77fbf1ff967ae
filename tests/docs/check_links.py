#!/usr/bin/python3
"""Every relative link of the documentation resolves: README.md, docs/*.md, assets/README.md.

A link is [text](target) or ![alt](target) outside code (fenced blocks and `spans`). A
target with a scheme (https:, mailto:) is left alone; any other names a file or folder
relative to the page, and its #anchor, or a bare #anchor, must be a heading of that page as
GitHub names it: lower case, punctuation other than - and _ dropped, spaces as -, a repeated
heading's slug followed by -1, -2, ...

Usage: check_links.py SOURCE_DIR [PAGE ...]   (pages relative to SOURCE_DIR; default: all)
Exit 0 when every link resolves, 1 with one line per broken link otherwise.
"""
import pathlib
import re
import sys

LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
FENCE = re.compile(r"^\s{0,3}(```|~~~)")


def prose_lines(text):
    """(line number, line) outside fenced code blocks, inline code blanked out."""
    fence = None
    for number, line in enumerate(text.split("\n"), 1):
        m = FENCE.match(line)
        if m:
            if fence is None:
                fence = m.group(1)
            elif m.group(1) == fence:
                fence = None
            continue
        if fence is None:
            yield number, re.sub(r"`[^`]*`", lambda c: " " * len(c.group(0)), line)


def slug(heading):
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link in a heading: its text
    text = text.replace("`", "").strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(page):
    seen = {}
    out = set()
    for _, line in prose_lines_raw(page.read_text()):
        m = HEADING.match(line)
        if not m:
            continue
        base = slug(m.group(2))
        n = seen.get(base, 0)
        seen[base] = n + 1
        out.add(base if n == 0 else f"{base}-{n}")
    return out


def prose_lines_raw(text):
    """Like prose_lines, but headings keep their code spans (they count for the slug)."""
    fence = None
    for number, line in enumerate(text.split("\n"), 1):
        m = FENCE.match(line)
        if m:
            if fence is None:
                fence = m.group(1)
            elif m.group(1) == fence:
                fence = None
            continue
        if fence is None:
            yield number, line


def prose(text):
    """The page with its code blanked out, line for line, so that a link may span lines."""
    lines = text.split("\n")
    kept = dict(prose_lines(text))
    return "\n".join(kept.get(n, "") for n in range(1, len(lines) + 1))


def broken_links(page, root):
    problems = []
    text = prose(page.read_text())
    for m in LINK.finditer(text):
        number = text.count("\n", 0, m.start()) + 1
        target = m.group(1)
        if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", target):
            continue
        path, _, anchor = target.partition("#")
        where = f"{page.relative_to(root)}:{number}: {target}"
        dest = (page.parent / path).resolve() if path else page
        if not dest.exists():
            problems.append(f"{where}: no such file {dest}")
            continue
        if root.resolve() not in dest.resolve().parents and dest.resolve() != root.resolve():
            problems.append(f"{where}: outside the source tree")
            continue
        if anchor:
            if dest.is_dir() or dest.suffix != ".md":
                problems.append(f"{where}: an anchor into a file that is not Markdown")
            elif anchor not in anchors(dest):
                problems.append(f"{where}: {dest.name} has no heading #{anchor}")
    return problems


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = pathlib.Path(argv[1])
    names = argv[2:] or ["README.md", "assets/README.md", *(str(p.relative_to(root)) for p in sorted((root / "docs").glob("*.md")))]
    pages = [root / name for name in names]
    missing = [str(p) for p in pages if not p.is_file()]
    if missing:
        print("no such page: " + ", ".join(missing))
        return 1
    problems = [p for page in pages for p in broken_links(page, root)]
    links = sum(len(LINK.findall(prose(page.read_text()))) for page in pages)
    for p in problems:
        print(p)
    print(f"{len(pages)} pages, {links} links, {len(problems)} broken")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
