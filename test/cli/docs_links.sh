#!/usr/bin/env bash
# The user documentation is self-contained: every relative link and image of README.md and
# docs/*.md names a file of the repository (and, with #anchor, a heading or <a id> in it), and no
# page refers to material outside the repository.
set -u
SRC=$2
python3 - "$SRC" <<'PY'
import os, re, sys

src = sys.argv[1]
pages = [os.path.join(src, "README.md")] + sorted(
    os.path.join(src, "docs", f) for f in os.listdir(os.path.join(src, "docs")) if f.endswith(".md"))
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^```.*?^```", re.S | re.M)


def anchors(path):
    """GitHub's heading slugs (lower case, punctuation dropped, spaces to hyphens, -1/-2 for
    repeats) and explicit <a id="..."> targets."""
    text = FENCE.sub("", open(path, encoding="utf-8").read())
    out, seen = set(re.findall(r'<a id="([^"]+)"', text)), {}
    for h in re.findall(r"^#{1,6}\s+(.*)$", text, re.M):
        s = re.sub(r"[^\w\- ]", "", h.strip().lower().replace("`", "")).replace(" ", "-")
        n = seen.get(s, 0)
        seen[s] = n + 1
        out.add(s if n == 0 else f"{s}-{n}")
    return out


bad = []
for page in pages:
    text = FENCE.sub("", open(page, encoding="utf-8").read())
    for word in ("paper.md", "mrpt-notes", "design.md", "style.md", "/work/", "shared/spec", "shared/seed"):
        if word in text:
            bad.append(f"{os.path.relpath(page, src)}: refers to '{word}', which is not in the repository")
    for target in LINK.findall(text):
        if re.match(r"[a-z]+:", target):  # http:, https:, mailto:
            continue
        path, _, anchor = target.partition("#")
        full = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
        where = f"{os.path.relpath(page, src)}: link {target}"
        if not os.path.exists(full):
            bad.append(f"{where}: {os.path.relpath(full, src)} does not exist")
        elif anchor and full.endswith(".md") and anchor not in anchors(full):
            bad.append(f"{where}: no heading or anchor '{anchor}' in {os.path.relpath(full, src)}")
# The code and data files too: comments that point into docs/ name a page and anchor that exist,
# and nothing refers to the team's material outside the repository.
DOCREF = re.compile(r"docs/([\w\-]+\.md)(?:#([^\s)`'\",;]+))?")
SKIP_DIRS = {".git", ".venv", "build", "node_modules", "__pycache__"}
for root, dirs, files in os.walk(src):
    dirs[:] = [d for d in dirs if d not in SKIP_DIRS and not d.startswith("build")]
    for f in files:
        path = os.path.join(root, f)
        rel = os.path.relpath(path, src)
        if rel.startswith("docs" + os.sep) or rel == "README.md" or rel == os.path.join("test", "cli", "docs_links.sh"):
            continue
        if not f.endswith((".h", ".cpp", ".py", ".sh", ".yaml", ".yml", ".txt", ".md", ".cmake", ".in", ".csv", ".ini")):
            continue
        try:
            text = open(path, encoding="utf-8").read()
        except (UnicodeDecodeError, OSError):
            continue
        for word in ("paper.md", "mrpt-notes", "design.md", "style.md", "shared/spec", "shared/seed"):
            if word in text:
                bad.append(f"{rel}: refers to '{word}', which is not in the repository")
        for page, anchor in DOCREF.findall(text):
            full = os.path.join(src, "docs", page)
            if not os.path.exists(full):
                bad.append(f"{rel}: refers to docs/{page}, which does not exist")
            elif anchor and anchor.rstrip(".:") not in anchors(full):
                bad.append(f"{rel}: no heading or anchor '{anchor}' in docs/{page}")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
PY
rc=$?
[ $rc -eq 0 ] && echo "docs links: ok"
exit $rc
