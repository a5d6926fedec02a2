#!/usr/bin/env python3
"""Checks that the sources stay readable: no file outside tests over 900 lines and no function
over 120 (docs/api.md). Prints each one over, longest first, and exits 1 if there is any.

    scripts/sizes.py [--top N]    # also list the N longest functions

A function is a brace block at namespace level (or a member defined in a class body) that follows
a parameter list; lines are counted from the line of its name to its closing brace."""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FOLDERS = ["vmrd", "validators", "converters", "annotator", "vmrn", "apps"]
MAX_FILE, MAX_FUNCTION = 900, 120


def strip(text):
    """The text with comments, strings and character literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    text = strip(open(path, encoding="utf-8", errors="replace").read())
    found = []
    # A body: `) [const] [noexcept] [override] [-> type] {` at any depth that is a namespace or
    # class scope. Scopes are tracked by what opened them.
    scopes = []  # "ns", "class", "fn", "other"
    i = 0
    for m in re.finditer(r"[{}]", text):
        pos = m.start()
        if m.group() == "{":
            before = text[max(0, pos - 400):pos]
            kind = "other"
            if not any(s[0] in ("fn", "other") for s in scopes):
                if re.search(r"\bnamespace\b[\w:\s]*$", before) or re.search(r'extern\s*$', before):
                    kind = "ns"
                elif re.search(r"\b(class|struct|union|enum)\b[^;{}()]*$", before):
                    kind = "class"
                elif re.search(r"\)\s*(const|noexcept|override|final|mutable|\s|->\s*[\w:<>,\s*&]+)*$", before) or re.search(r"\)\s*:\s*[^;{}]*$", before):
                    kind = "fn"
            scopes.append((kind, pos))
        else:
            if not scopes:
                continue
            kind, start = scopes.pop()
            if kind == "fn":
                head = text[:start]
                # The line of the function's name: back to the '(' matching the last ')'.
                depth, k = 0, head.rfind(")")
                while k >= 0:
                    if head[k] == ")":
                        depth += 1
                    elif head[k] == "(":
                        depth -= 1
                        if depth == 0:
                            break
                    k -= 1
                name = re.search(r"([\w:~<>]+)\s*$", head[:max(k, 0)])
                first = head.count("\n", 0, max(k, 0)) + 1
                last = text.count("\n", 0, pos) + 1
                found.append((last - first + 1, name.group(1) if name else "?", first))
    return found


def main():
    top = int(sys.argv[sys.argv.index("--top") + 1]) if "--top" in sys.argv else 0
    files, funcs = [], []
    for folder in FOLDERS:
        for base, _, names in os.walk(os.path.join(ROOT, folder)):
            for name in names:
                if not name.endswith((".cpp", ".hpp")):
                    continue
                path = os.path.join(base, name)
                rel = os.path.relpath(path, ROOT)
                lines = open(path, encoding="utf-8", errors="replace").read().count("\n")
                files.append((lines, rel))
                funcs += [(n, rel, f, line) for n, f, line in functions(path)]
    over_files = sorted((f for f in files if f[0] > MAX_FILE), reverse=True)
    over_funcs = sorted((f for f in funcs if f[0] > MAX_FUNCTION), reverse=True)
    for lines, rel in over_files:
        print(f"{rel}: {lines} lines (at most {MAX_FILE})")
    for n, rel, f, line in over_funcs:
        print(f"{rel}:{line}: {f}: {n} lines (at most {MAX_FUNCTION})")
    if top:
        print(f"the {top} longest functions:")
        for n, rel, f, line in sorted(funcs, reverse=True)[:top]:
            print(f"  {n:4d}  {rel}:{line}: {f}")
    return 1 if over_files or over_funcs else 0


if __name__ == "__main__":
    sys.exit(main())
