#!/usr/bin/env python3
"""Renders a tutorial step as a doxygen (markdown) page, the way deal.II renders its step-N programs:
the introduction (doc/intro.dox), the commented program, the results (doc/results.dox).

In the program, a run of `//` comment lines between code becomes prose, `@sect3{Title}` and
`@sect4{Title}` in it become headings, and the code between comments becomes code blocks;
the program's opening block comment (which only says where the documentation is) is left
out. At the end the plain program follows, without comments.

    tutorial_page.py STEP_DIR OUTPUT.md
"""
import os
import re
import sys


def commented_program(source, anchor):
    lines = source.split("\n")
    # skip the opening /* ... */ block
    i = 0
    if lines and lines[0].lstrip().startswith("/*"):
        while i < len(lines) and "*/" not in lines[i]:
            i += 1
        i += 1
    out, code, prose = [], [], []
    n_sections = 0

    def flush_code():
        while code and not code[-1].strip():
            code.pop()
        while code and not code[0].strip():
            code.pop(0)
        if code:
            out.append("@code")
            out.extend(code)
            out.append("@endcode")
        code.clear()

    def flush_prose():
        nonlocal n_sections
        text = []
        for line in prose:
            m = re.match(r"\s*@sect([34])\{(.*)\}\s*$", line)
            if m:
                n_sections += 1
                level = "###" if m.group(1) == "3" else "####"
                text.append("")
                text.append(f'<a name="{anchor}_{n_sections}"></a>')
                text.append(f"{level} {m.group(2)}")
                text.append("")
            else:
                text.append(line)
        out.extend(text)
        out.append("")
        prose.clear()

    for line in lines[i:]:
        stripped = line.strip()
        # a whole-line comment that is not a trailing or a doxygen one
        if stripped.startswith("//") and not stripped.startswith("///"):
            if code:
                flush_code()
            prose.append(stripped[2:].removeprefix(" "))
        else:
            if prose:
                flush_prose()
            code.append(line)
    if prose:
        flush_prose()
    flush_code()
    return "\n".join(out)


def plain_program(source):
    lines = []
    in_block = False
    for line in source.split("\n"):
        s = line.strip()
        if in_block:
            if "*/" in s:
                in_block = False
            continue
        if s.startswith("/*") and not s.startswith("/**"):
            in_block = "*/" not in s
            continue
        if s.startswith("//") and not s.startswith("///"):
            continue
        lines.append(line)
    text = re.sub(r"\n{3,}", "\n\n", "\n".join(lines)).strip("\n")
    return "@code\n" + text + "\n@endcode"


def main():
    step_dir, output = sys.argv[1], sys.argv[2]
    name = os.path.basename(os.path.normpath(step_dir))
    anchor = name.replace("-", "_")
    source = open(os.path.join(step_dir, name + ".cc")).read()
    # the title: the opening comment's first sentence, after "ifem tutorial step-N:"
    opening = []
    for line in source.split("\n"):
        line = line.strip().lstrip("/*").strip()
        if not line:
            break
        opening.append(line)
    m = re.match(r"ifem tutorial %s:\s*(.*?)(\.\s+(?=[A-Z])|\.?$)" % re.escape(name), " ".join(opening))
    title = m.group(1) if m else name
    parts = [f"{name}: {title} {{#{anchor}}}\n" + "=" * 20 + "\n"]
    parts.append(open(os.path.join(step_dir, "doc", "intro.dox")).read())
    parts.append('<a name="CommProg"></a>\n<h1>The commented program</h1>\n')
    parts.append(commented_program(source, anchor))
    parts.append(open(os.path.join(step_dir, "doc", "results.dox")).read())
    parts.append('<a name="PlainProg"></a>\n<h1>The plain program</h1>\n')
    parts.append(plain_program(source))
    text = "\n".join(parts)
    # anchors are global in doxygen: the page's own ones get its name
    text = re.sub(r'<a name="(?!%s_)([^"]+)"></a>' % anchor, r'<a name="%s_\1"></a>' % anchor, text)
    open(output, "w").write(text)


if __name__ == "__main__":
    main()
