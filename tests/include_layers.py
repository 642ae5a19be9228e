#!/usr/bin/env python3
"""The dependency rule between brougham's parts (docs/design.md), checked on every include.

Each part is a folder, mirrored in include/brougham/<part>/ (public) and src/<part>/
(private). A file may include headers of its own part and of the parts it is allowed to use
below; it never reaches up. The table below is the rule; the test fails with file:line for
every include that breaks it.

Usage: include_layers.py [SOURCE_DIR]
"""
import pathlib
import re
import sys

# From the ground up: each part and the parts below it that it may use. A part's allowance is
# no wider than the parts listed before it; most need fewer.
ALLOWED = {
    'core': set(),
    'math': {'core'},
    'image': {'core', 'math'},
    'assets': {'core', 'math', 'image'},
    'scene': {'core', 'math', 'image', 'assets'},
    # The rasterizer draws meshes into framebuffers; it knows nothing of scenes or shading.
    'raster': {'core', 'math', 'image', 'assets'},
    'shading': {'core', 'math', 'image', 'assets', 'raster'},
    'render': {'core', 'math', 'image', 'assets', 'scene', 'raster', 'shading'},
    'views': {'core', 'math', 'image', 'assets', 'scene', 'raster', 'shading', 'render'},
    'frames': {'core', 'math', 'image', 'assets', 'scene', 'raster', 'shading', 'render',
               'views'},
    'golden': {'core', 'math', 'image', 'assets', 'scene', 'raster', 'shading', 'render',
               'views', 'frames'},
}
ORDER = list(ALLOWED)
# Beside the parts, at the top: the command line and the OpenImageIO plugin may use any part,
# and no part may include them.
TOP = {'cli', 'oiio_plugin'}
# Of assets/, the rasterizer uses the mesh type only.
ONLY = {('raster', 'assets'): {'brougham/assets/mesh.hpp'}}

INCLUDE = re.compile(r'^\s*#\s*include\s*["<]([^">]+)[">]')


def part_of_file(root, path):
    rel = path.relative_to(root).parts
    if rel[0] == 'include' and len(rel) > 3 and rel[1] == 'brougham':
        return rel[2]
    if rel[0] == 'src' and len(rel) > 2:
        return rel[1]
    return None


def part_of_include(root, name):
    """The part an include names, or None for a header outside the project."""
    parts = name.split('/')
    if parts[0] == 'brougham' and len(parts) > 2:
        return parts[1]
    if len(parts) > 1 and (root / 'src' / name).is_file():
        return parts[0] # a private header, spelled from src/
    return None


def check(root):
    problems = []
    files = sorted(p for d in ('include/brougham', 'src') for p in (root / d).rglob('*')
                   if p.suffix in ('.hpp', '.cpp', '.h', '.in'))
    for path in files:
        here = part_of_file(root, path)
        if here is None:
            continue
        if here not in ALLOWED and here not in TOP:
            problems.append(f'{path.relative_to(root)}: folder {here}/ is not a part '
                            f'(tests/include_layers.py lists them)')
            continue
        for number, line in enumerate(path.read_text(encoding='utf-8').splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            name = m.group(1)
            if not name.startswith('brougham/') and '/' not in name:
                if (path.parent / name).is_file():
                    problems.append(f'{path.relative_to(root)}:{number}: "{name}": spell a '
                                    f'project header from its part ("{here}/{name}")')
                continue
            there = part_of_include(root, name)
            if there is None or there == here:
                continue
            where = f'{path.relative_to(root)}:{number}'
            if there in TOP:
                problems.append(f'{where}: {here}/ includes "{name}" from {there}/, which '
                                f'sits above every part')
            elif there not in ALLOWED:
                problems.append(f'{where}: "{name}" names no part')
            elif here in TOP:
                continue
            elif there not in ALLOWED[here]:
                above = ORDER.index(there) > ORDER.index(here)
                problems.append(f'{where}: {here}/ includes "{name}" from {there}/, '
                                + ('a part above it' if above else
                                   f'which {here}/ does not use (tests/include_layers.py)'))
            elif (here, there) in ONLY and name not in ONLY[(here, there)]:
                allowed = ', '.join(sorted(ONLY[(here, there)]))
                problems.append(f'{where}: {here}/ may use only {allowed} of {there}/, '
                                f'not "{name}"')
    return problems


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else
                        pathlib.Path(__file__).resolve().parent.parent)
    problems = check(root)
    for p in problems:
        print(p)
    if problems:
        print(f'include_layers: {len(problems)} include(s) break the dependency rule '
              f'(docs/design.md)')
        return 1
    print('include_layers: every include follows the dependency rule')
    return 0


if __name__ == '__main__':
    sys.exit(main())
