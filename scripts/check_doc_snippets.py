#!/usr/bin/python3
"""Every code snippet in the docs runs as a test.

    /usr/bin/python3 scripts/check_doc_snippets.py --brace PATH/TO/brace [--source-dir .] [--list] [FILE.md ...]
    /usr/bin/python3 scripts/check_doc_snippets.py --yaml-keys [--source-dir .]

Scans docs/**/*.md (or the files given) for fenced code blocks and runs the runnable ones, page
by page, in a fresh temporary directory per page (so a file written or a result produced by one
block is there for the next blocks of the same page). The convention (docs/guide/README.md):

  - a ```console block is run: every line starting with "$ " is a command (a trailing "\\"
    continues it on the next line), run by bash in the page's directory with the brace under
    test first on PATH and `examples` linked to the source tree's examples/; the other lines
    are sample output, shown to the reader and not compared;
  - an HTML comment right before a block (blank lines allowed in between) modifies it:
      <!-- doc-test: file NAME -->   write the block's text to NAME (any language: yaml, csv ...)
      <!-- doc-test: skip REASON -->  do not run it (reported with the reason; the reason is required)
      <!-- doc-test: exit N -->       every command of the block must exit with N (default 0)
      <!-- doc-test: expect TEXT -->  the block's combined stdout + stderr must contain TEXT
  - every other block (python, text, a yaml block without "file", ...) is not run; python blocks
    are the Python module's to test (tests/python).
A failing snippet is reported as FILE:LINE (the line of its opening fence) with the command, its
exit code and the tail of its output. Exit 0 when every run snippet passed, 1 otherwise, 2 on
bad arguments or a malformed directive.

--yaml-keys: checks that every key the YAML readers accept (the string literals of the
check_keys({...}) calls and the key tables in src/io/yaml/*_yaml.cpp and src/io/detail/) is named in
the docs: a word of an inline code span or a fenced block of some docs/**/*.md page (the model
format: docs/model-format.md and docs/guide/yaml-keys.md; other formats document their own keys).
Exit 1 naming the undocumented keys.
"""
import argparse
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

FENCE = re.compile(r"^(\s*)(```+|~~~+)\s*([\w+-]*)\s*(.*)$")
DIRECTIVE = re.compile(r"^\s*<!--\s*doc-test:\s*(\w+)\s*(.*?)\s*-->\s*$")


class Block:
    def __init__(self, path, line, lang, text, directives):
        self.path, self.line, self.lang, self.text = path, line, lang, text
        self.file = None
        self.skip = None
        self.exit = 0
        self.expect = []
        for name, arg, dline in directives:
            if name == "file":
                if not arg:
                    raise ValueError(f"{path}:{dline}: doc-test file needs a name")
                self.file = arg
            elif name == "skip":
                if not arg:
                    raise ValueError(f"{path}:{dline}: doc-test skip needs a reason")
                self.skip = arg
            elif name == "exit":
                try:
                    self.exit = int(arg)
                except ValueError:
                    raise ValueError(f"{path}:{dline}: doc-test exit needs an integer, got '{arg}'")
            elif name == "expect":
                if not arg:
                    raise ValueError(f"{path}:{dline}: doc-test expect needs a text")
                self.expect.append(arg)
            else:
                raise ValueError(f"{path}:{dline}: unknown doc-test directive '{name}' (file, skip, exit, expect)")

    @property
    def runnable(self):
        return self.file is not None or self.lang == "console"

    def commands(self):
        """[(line number, command)] of a console block."""
        out, current, start = [], None, 0
        for i, line in enumerate(self.text.splitlines()):
            n = self.line + 1 + i
            if current is not None:
                current += "\n" + line
                if not line.endswith("\\"):
                    out.append((start, current))
                    current = None
                continue
            if line.startswith("$ "):
                cmd = line[2:]
                if cmd.endswith("\\"):
                    current, start = cmd, n
                else:
                    out.append((n, cmd))
        if current is not None:
            out.append((start, current))
        return out


def parse(path):
    """The fenced blocks of a Markdown file with their directives."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    blocks, pending = [], []
    i = 0
    while i < len(lines):
        line = lines[i]
        d = DIRECTIVE.match(line)
        if d:
            pending.append((d.group(1), d.group(2), i + 1))
        m = FENCE.match(line)
        if m:
            fence, lang, start = m.group(2), m.group(3).lower(), i + 1
            body = []
            i += 1
            while i < len(lines) and not lines[i].strip().startswith(fence):
                body.append(lines[i])
                i += 1
            blocks.append(Block(path, start, lang, "\n".join(body) + "\n", pending))
            pending = []
        elif line.strip() and not d:
            if pending:
                raise ValueError(f"{path}:{pending[0][2]}: doc-test directive not followed by a code block")
        i += 1
    if pending:
        raise ValueError(f"{path}:{pending[0][2]}: doc-test directive at the end of the file")
    return blocks


def run_page(path, blocks, brace, source_dir, rel, timeout):
    """Runs the runnable blocks of one page; returns (passed, failed, skipped) lists of messages."""
    passed, failed, skipped = [], [], []
    work = tempfile.mkdtemp(prefix="brace-doc-")
    bin_dir = os.path.join(work, ".bin")
    os.makedirs(bin_dir)
    os.symlink(os.path.abspath(brace), os.path.join(bin_dir, "brace"))
    if os.path.isdir(os.path.join(source_dir, "examples")):
        os.symlink(os.path.join(source_dir, "examples"), os.path.join(work, "examples"))
    env = dict(os.environ)
    env["PATH"] = bin_dir + os.pathsep + env.get("PATH", "")
    env["BRACE_SOURCE_DIR"] = source_dir
    try:
        for b in blocks:
            where = f"{rel}:{b.line}"
            if not b.runnable:
                continue
            if b.skip:
                skipped.append(f"{where}: not run: {b.skip}")
                continue
            if b.file:
                target = os.path.join(work, b.file)
                os.makedirs(os.path.dirname(target) or work, exist_ok=True)
                with open(target, "w", encoding="utf-8") as f:
                    f.write(b.text)
                passed.append(f"{where}: wrote {b.file}")
                if b.lang != "console":
                    continue
            output, ok, t0 = "", True, time.time()
            for n, cmd in b.commands():
                try:
                    p = subprocess.run(["bash", "-c", cmd], cwd=work, env=env, capture_output=True, text=True,
                                       timeout=timeout)
                    code, text = p.returncode, p.stdout + p.stderr
                except subprocess.TimeoutExpired as e:
                    partial = e.stdout or ""
                    code = f"timeout after {timeout:.0f} s"
                    text = partial.decode(errors="replace") if isinstance(partial, bytes) else partial
                output += text
                if code != b.exit:
                    tail = "\n".join("    " + l for l in text.splitlines()[-15:])
                    failed.append(f"{rel}:{n}: `{cmd}` exited {code} (expected {b.exit})\n{tail}")
                    ok = False
                    break
            if ok:
                for e in b.expect:
                    if e not in output:
                        tail = "\n".join("    " + l for l in output.splitlines()[-15:])
                        failed.append(f"{where}: output does not contain '{e}'\n{tail}")
                        ok = False
            if ok:
                passed.append(f"{where}: {len(b.commands())} command(s) in {time.time() - t0:.1f} s")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return passed, failed, skipped


def documented_yaml_keys(source_dir):
    """Keys accepted by the readers that no key table of the docs names (as `key`)."""
    keys = {}
    sources = glob.glob(os.path.join(source_dir, "src", "io", "yaml", "*_yaml.cpp")) + glob.glob(
        os.path.join(source_dir, "src", "io", "detail", "*.hpp"))
    for path in sorted(sources):
        with open(path, encoding="utf-8") as f:
            text = f.read()
        chunks = re.findall(r"check_keys\(\s*\{([^}]*)\}", text)
        chunks += re.findall(r"k\w*Keys\w*\[\]\s*=\s*\{([^}]*)\}", text)
        for chunk in chunks:
            for k in re.findall(r'"([A-Za-z_][A-Za-z0-9_]*)"', chunk):
                keys.setdefault(k, os.path.relpath(path, source_dir))
    docs = ""
    for d in sorted(glob.glob(os.path.join(source_dir, "docs", "**", "*.md"), recursive=True)):
        with open(d, encoding="utf-8") as f:
            docs += f.read() + "\n"
    # a key counts as documented when it is a word of an inline code span or of a fenced block
    code = "\n".join(re.findall(r"```.*?```", docs, flags=re.S) + re.findall(r"`[^`\n]+`", docs))
    missing = sorted(k for k in keys if not re.search(r"(?<![\w])%s(?![\w])" % re.escape(k), code))
    return keys, missing


def main(argv):
    ap = argparse.ArgumentParser(description="run the runnable code snippets of the docs")
    ap.add_argument("--brace", help="the brace executable under test")
    ap.add_argument("--source-dir", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    ap.add_argument("--timeout", type=float, default=120.0, help="seconds per command")
    ap.add_argument("--list", action="store_true", help="list the blocks and what would be done")
    ap.add_argument("--yaml-keys", action="store_true", help="check that the docs name every YAML key")
    ap.add_argument("files", nargs="*")
    a = ap.parse_args(argv[1:])
    source_dir = os.path.abspath(a.source_dir)

    if a.yaml_keys:
        keys, missing = documented_yaml_keys(source_dir)
        if not keys:
            print("check_doc_snippets.py: found no check_keys in src/io", file=sys.stderr)
            return 2
        if missing:
            for k in missing:
                print(f"undocumented YAML key `{k}` (accepted in {keys[k]}): document it (model keys: "
                      "docs/guide/yaml-keys.md)")
            return 1
        print(f"all {len(keys)} YAML keys of src/io are documented")
        return 0

    files = a.files or sorted(glob.glob(os.path.join(source_dir, "docs", "**", "*.md"), recursive=True))
    pages = []
    try:
        for path in files:
            pages.append((path, parse(path)))
    except ValueError as e:
        print(f"check_doc_snippets.py: {e}", file=sys.stderr)
        return 2
    if a.list:
        for path, blocks in pages:
            rel = os.path.relpath(path, source_dir)
            for b in blocks:
                what = ("skip: " + b.skip) if b.skip else ("write " + b.file) if b.file else \
                    (f"run {len(b.commands())} command(s)" if b.lang == "console" else "not run")
                print(f"{rel}:{b.line}: ```{b.lang or ''} {what}")
        return 0
    if not a.brace or not os.access(a.brace, os.X_OK):
        print(f"check_doc_snippets.py: --brace must name the brace executable (got {a.brace})", file=sys.stderr)
        return 2
    passed, failed, skipped, other = [], [], [], {}
    t0 = time.time()
    for path, blocks in pages:
        rel = os.path.relpath(path, source_dir)
        for b in blocks:
            if not b.runnable:
                other[b.lang or "plain"] = other.get(b.lang or "plain", 0) + 1
        if any(b.runnable for b in blocks):
            p, f, s = run_page(path, blocks, a.brace, source_dir, rel, a.timeout)
            passed += p
            failed += f
            skipped += s
    for m in passed:
        print("ok      " + m)
    for m in skipped:
        print("skipped " + m)
    for m in failed:
        print("FAILED  " + m)
    print(f"{len(passed)} snippets passed, {len(failed)} failed, {len(skipped)} skipped (with a reason) in "
          f"{time.time() - t0:.1f} s; not runnable by convention: "
          + ", ".join(f"{n} {lang}" for lang, n in sorted(other.items())))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
