#!/usr/bin/env python3
"""Checks that docs/using-the-library.md's code block is the
readme-snippet region of tutorials/tutorial_1_1_polar_cap.cpp.

    checkReadmeSnippet.py docs/using-the-library.md tutorials/tutorial_1_1_polar_cap.cpp [--update]

The region is the lines strictly between `// [readme-snippet]` and
`// [/readme-snippet]`, with their common indentation removed. The doc
block is the first ```cpp fence after the line `# Using the library`.
Exit status 1 (with a diff) when they differ; --update rewrites the doc
block from the tutorial instead.
"""
import difflib
import sys

SECTION = "# Using the library"
BEGIN, END = "// [readme-snippet]", "// [/readme-snippet]"


def tutorial_region(path):
    lines = open(path, encoding="utf-8").read().split("\n")
    starts = [i for i, l in enumerate(lines) if l.strip() == BEGIN]
    ends = [i for i, l in enumerate(lines) if l.strip() == END]
    if len(starts) != 1 or len(ends) != 1 or ends[0] <= starts[0]:
        sys.exit(f"{path}: expected one '{BEGIN}' ... '{END}' region")
    region = lines[starts[0] + 1:ends[0]]
    indent = min((len(l) - len(l.lstrip(" ")) for l in region if l.strip()), default=0)
    return [l[indent:] if l.strip() else "" for l in region]


def readme_block(lines, path):
    """(first, last) line indices of the block's content."""
    try:
        section = lines.index(SECTION)
    except ValueError:
        sys.exit(f"{path}: no '{SECTION}' section")
    for i in range(section + 1, len(lines)):
        if lines[i].startswith("## "):
            break
        if lines[i].strip() == "```cpp":
            for j in range(i + 1, len(lines)):
                if lines[j].strip() == "```":
                    return i + 1, j
            break
    sys.exit(f"{path}: no ```cpp block in '{SECTION}'")


def main():
    args = [a for a in sys.argv[1:] if a != "--update"]
    if len(args) != 2:
        sys.exit(__doc__)
    readme, tutorial = args
    region = tutorial_region(tutorial)
    lines = open(readme, encoding="utf-8").read().split("\n")
    first, last = readme_block(lines, readme)
    if "--update" in sys.argv:
        lines[first:last] = region
        open(readme, "w", encoding="utf-8").write("\n".join(lines))
        return 0
    block = lines[first:last]
    if block == region:
        print(f"README's '{SECTION}' block = {tutorial}'s region ({len(region)} lines)")
        return 0
    print(f"README's '{SECTION}' block differs from {tutorial}'s readme-snippet region:")
    sys.stdout.writelines(difflib.unified_diff([l + "\n" for l in block],
                                               [l + "\n" for l in region],
                                               "README.md", "tutorial_1_1_polar_cap.cpp"))
    return 1


if __name__ == "__main__":
    sys.exit(main())
