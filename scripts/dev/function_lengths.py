#!/usr/bin/env python3
"""Lists C++ function bodies longer than a limit (default 100 lines) under the given folders.

A small brace matcher, not a parser: it strips comments, string and character literals, then
treats a `{` as a function body when the text before it (back to the previous `;`, `{` or `}`)
ends with a parameter list (`)` optionally followed by const/override/noexcept/an initializer
list) and does not start a class, namespace, enum or control statement. Bodies are measured
from the line of `{` to the line of its `}`; nested lambdas count toward their function.
Exit status 1 when any function is longer than the limit (used by ctest: lint.function_length).
"""
import re
import sys
from pathlib import Path

CONTROL = re.compile(r'\b(if|for|while|switch|catch|do|else)\s*(\(|$)')
TYPE_DECL = re.compile(r'\b(class|struct|union|enum|namespace)\b[^()]*$')


def strip(text):
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith('//', i):
            j = text.find('\n', i)
            i = n if j < 0 else j
        elif text.startswith('/*', i):
            j = text.find('*/', i + 2)
            seg = text[i:(n if j < 0 else j + 2)]
            out.append('\n' * seg.count('\n'))
            i = n if j < 0 else j + 2
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(')' + (m.group(1) if m else '') + '"', i)
            seg = text[i:(n if end < 0 else end + 2 + len(m.group(1) if m else ''))]
            out.append('""' + '\n' * seg.count('\n'))
            i += len(seg)
        elif c in '"\'':
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == '\\' else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return ''.join(out)


def functions(path):
    text = strip(path.read_text(errors='replace'))
    stack, found, last = [], [], 0  # stack of (is_function_body, start_line)
    line = 1
    for i, c in enumerate(text):
        if c == '\n':
            line += 1
        elif c in ';':
            last = i + 1
        elif c == '{':
            head = text[last:i].strip()
            inside_function = any(f for f, _ in stack)
            is_fn = (not inside_function and head.endswith((')', 'const', 'override', 'noexcept', 'final'))
                     or (not inside_function and re.search(r'\)\s*(const\s*)?(noexcept\s*)?(override\s*)?:\s*[\w:]+\s*[({]', head) is not None))
            is_fn = is_fn and not CONTROL.search(head.split('\n')[-1]) and not TYPE_DECL.search(head)
            is_fn = is_fn and '=' not in head.split(')')[-1]
            stack.append((is_fn, line))
            last = i + 1
        elif c == '}':
            if stack:
                is_fn, start = stack.pop()
                if is_fn:
                    name = re.sub(r'\s+', ' ', text[max(0, text.rfind('\n', 0, text.rfind('(', 0, i))):text.find('(', max(0, text.rfind('\n', 0, text.rfind('(', 0, i))))].strip())
                    found.append((start, line, line - start + 1))
            last = i + 1
    return found


def main():
    limit = 100
    args = sys.argv[1:]
    if args and args[0].startswith('--limit='):
        limit = int(args.pop(0).split('=', 1)[1])
    bad = []
    for root in args:
        for p in sorted(Path(root).rglob('*')):
            if p.suffix in ('.cpp', '.h', '.hpp', '.cc'):
                for start, end, n in functions(p):
                    if n > limit:
                        bad.append(f'{p}:{start}: function body of {n} lines (lines {start}-{end}; limit {limit})')
    print('\n'.join(bad) if bad else f'no function longer than {limit} lines')
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main())
