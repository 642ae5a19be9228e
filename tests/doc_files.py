#!/usr/bin/env python3
"""Files a page shows whole are the files in the repository.

A fenced block whose info string names a file, ```cpp file=examples/custom_shader/main.cpp, must
hold exactly that file's text, so a page that says "the whole file" cannot drift from the file
CI builds. Checks every docs/*.md and exercises/**/README.md; fails with page:line per block.

Usage: doc_files.py [SOURCE_DIR]
"""
import pathlib
import re
import sys

FENCE = re.compile(r'^```(\S*)(.*)$')
FILE = re.compile(r'\bfile=(\S+)')


def check(root):
    problems, checked = [], 0
    pages = sorted(root.glob('docs/*.md')) + sorted(root.glob('exercises/**/README.md'))
    for page in pages:
        lines = page.read_text(encoding='utf-8').splitlines(keepends=True)
        i = 0
        while i < len(lines):
            m = FENCE.match(lines[i].rstrip('\n'))
            if not m:
                i += 1
                continue
            start, named = i, FILE.search(m.group(2))
            i += 1
            body = []
            while i < len(lines) and not lines[i].startswith('```'):
                body.append(lines[i])
                i += 1
            i += 1  # the closing fence
            if not named:
                continue
            checked += 1
            where = f'{page.relative_to(root)}:{start + 1}'
            target = root / named.group(1)
            if not target.is_file():
                problems.append(f'{where}: {named.group(1)} does not exist')
            elif target.read_text(encoding='utf-8') != ''.join(body):
                problems.append(f'{where}: the block is not {named.group(1)} as it is')
    return problems, checked


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else
                        pathlib.Path(__file__).resolve().parent.parent)
    problems, checked = check(root)
    for p in problems:
        print(p)
    if problems:
        print(f'doc_files: {len(problems)} of {checked} blocks differ from their files')
        return 1
    print(f'doc_files: {checked} blocks are their files as they are')
    return 0 if checked else 1


if __name__ == '__main__':
    sys.exit(main())
