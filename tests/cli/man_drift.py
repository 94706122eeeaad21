#!/usr/bin/env python3
"""The man page cannot drift from the program (man_matches_help.sh checks the option names):

  choices   every choice list of --help (CLI11's {a,b,c}, or "Comma-separated: a, b, c") is in
            the man page's entry of that option, and every "OPTION a|b|c" list of the man page
            (SYNOPSIS) is exactly the program's;
  json      the keys the man page gives for `sun --json` and `info --json` (the bold words of its
            "one object with the keys ..." sentence; those after --dem or --time come only with
            that option) are exactly the keys of the real JSON output;
  render    `MANWIDTH=80 man --warnings -l` prints nothing on stderr (no groff warning).

usage: man_drift.py (choices | json | render) HILLSHADOW MAN_PAGE SAMPLE_DEM
exit 77 = skipped (render without man-db, unless HILLSHADOW_REQUIRE_TOOLS=1)
"""
import json
import os
import re
import shutil
import subprocess
import sys

FONT_MACROS = {".B", ".I", ".BR", ".RB", ".IR", ".RI", ".BI", ".IB"}


def unescape(text):
    text = re.sub(r"\\f[BIRP]", "", text)
    text = re.sub(r"\\\(..", " ", text)  # \(mu, \(de, ...
    return text.replace("\\-", "-").replace("\\&", "").replace("\\%", "").replace("\\^", "").replace("\\|", "")


def roff_arguments(rest):
    """A macro's arguments: blank-separated, double quotes group."""
    return [a if not a.startswith('"') else a[1:-1] for a in re.findall(r'"[^"]*"|\S+', rest)]


def plain_line(line):
    """One source line as the text groff sets: font macros join their arguments (.B and .I with
    blanks, the alternating ones without), other requests set nothing."""
    if line.startswith("."):
        macro, _, rest = line.partition(" ")
        if macro not in FONT_MACROS:
            return ""
        args = roff_arguments(rest)
        return unescape((" " if macro in (".B", ".I") else "").join(args))
    return unescape(line)


def help_entries(hs):
    """(option names, description) of every option of every subcommand's --help."""
    top = run([hs, "--help"])
    commands = re.findall(r"^  ([a-z]+) ", top.split("Subcommands:")[1], re.M)
    entries = []
    for command in commands:
        current = None
        for line in run([hs, command, "--help"]).splitlines():
            m = re.match(r"^  (-[\w-]+(?:,-[\w-]+)*)(.*)$", line)
            if m:
                current = [m.group(1).split(","), m.group(2)]
                entries.append(current)
            elif current and line.startswith("    "):
                current[1] += " " + line.strip()
            else:
                current = None
    return entries


def choices_of(description):
    m = re.search(r":\{([^}]*)\}", description)
    if m:
        return m.group(1).split(",")
    m = re.search(r"Comma-separated: ([\w-]+(?:, [\w-]+)*)", description)
    return m.group(1).split(", ") if m else None


def man_entries(source):
    """(tag, body) of every .TP entry, as plain text."""
    entries, tag, body, state = [], None, [], None
    for line in source.splitlines() + [".SH END"]:
        if line.startswith((".TP", ".SH", ".SS", ".PP")):
            if tag is not None:
                entries.append((tag, " ".join(body)))
            tag, body, state = None, [], "tag" if line.startswith(".TP") else None
        elif state == "tag":
            tag, state = plain_line(line), "body"
        elif state == "body":
            body.append(plain_line(line))
    return entries


def word_in(word, text):
    return re.search(r"(?<![\w-])" + re.escape(word) + r"(?![\w-])", text) is not None


def check_choices(hs, man, _sample):
    source = open(man).read()
    entries = man_entries(source)
    flat = " ".join(plain_line(l) for l in source.splitlines())
    problems, checked = [], {}
    # An option that several subcommands share by name may offer each its own choices (mask's
    # --backend and horizon's): a list the man page gives must be one of them.
    lists = {}
    for names, description in help_entries(hs):
        if choices_of(description):
            for name in names:
                lists.setdefault(name, []).append(sorted(choices_of(description)))
    for names, description in help_entries(hs):
        choices = choices_of(description)
        if not choices:
            continue
        long_names = [n for n in names if n.startswith("--")]
        key = tuple(long_names)
        if checked.get(key) == choices:
            continue  # the same option in another subcommand
        checked[key] = choices
        before = len(problems)
        tagged = [body for tag, body in entries if any(word_in(n, tag) for n in long_names)]
        if not tagged:
            problems.append(f"{names[-1]}: no entry in the man page's OPTIONS")
        for body in tagged:
            missing = [c for c in choices if not word_in(c, body)]
            if missing:
                problems.append(f"{names[-1]}: choices {missing} of --help are not in its man page entry")
        for name in names:
            for m in re.finditer(r"(?<![\w-])" + re.escape(name) + r"\s+\[?([\w.-]+(?:\s*\|\s*[\w.-]+)+)", flat):
                listed = [c.strip() for c in m.group(1).split("|")]
                if sorted(listed) not in lists[name]:
                    problems.append(f"man page lists '{name} {'|'.join(listed)}', --help's choices are {choices}")
        print(f"{'ok  ' if len(problems) == before else 'FAIL'} {names[-1]}: {', '.join(choices)}")
    if not checked:
        problems.append("no choice list found in --help")
    return problems


def man_json_keys(source, section, option):
    """The bold keys of the section's "one object with the keys ..." sentence: those before
    OPTION's mention, and those after it."""
    text = source.split(f".SS {section}\n", 1)[1].split("\n.S", 1)[0]
    start = text.find("one object with the keys")
    if start < 0:
        return None, None
    sentence = []
    for line in text[start:].splitlines():
        sentence.append(line)
        if not line.startswith(".") and line.rstrip().endswith("."):
            break
    sentence = "\n".join(sentence)
    mention = "\\-\\-" + option[2:].replace("-", "\\-")
    before, _, after = sentence.partition(mention)
    bold = lambda t: re.findall(r"\\fB(?:\\%)?(\w+)\\fR", t)  # \% keeps a key unhyphenated
    return bold(before), bold(after)


def json_keys(command):
    return list(json.loads(run(command)).keys())


def check_json(hs, man, sample):
    source = open(man).read()
    when = ["--time", "2026-06-21T12:00Z"]
    cases = [
        ("sun", "--dem", [hs, "sun", "--lat", "54.69", "--lon", "25.28", *when, "--json"],
         [hs, "sun", "--dem", sample, *when, "--json"]),
        ("info", "--time", [hs, "info", sample, "--json"], [hs, "info", sample, "--json", *when]),
    ]
    problems = []
    for section, option, plain, extended in cases:
        base, extra = man_json_keys(source, section, option)
        if not base:
            problems.append(f"{section}: no 'one object with the keys \\fB...\\fR' sentence in the man page")
            continue
        for label, documented, command in ((f"{section} --json", base, plain),
                                           (f"{section} {option} --json", base + extra, extended)):
            real = json_keys(command)
            missing = [k for k in real if k not in documented]
            promised = [k for k in documented if k not in real]
            if missing:
                problems.append(f"{label}: keys {missing} are not in the man page")
            if promised:
                problems.append(f"{label}: the man page promises keys {promised} the output does not have")
            print(f"{'ok  ' if not (missing or promised) else 'FAIL'} {label}: {', '.join(real)}")
    return problems


def check_render(_hs, man, _sample):
    if not shutil.which("man"):
        if os.environ.get("HILLSHADOW_REQUIRE_TOOLS") == "1":
            return ["man (man-db) not installed, and HILLSHADOW_REQUIRE_TOOLS=1 requires it"]
        print("skipped: man (man-db) not installed")
        sys.exit(77)
    r = subprocess.run(["man", "--warnings", "-l", man], env=dict(os.environ, MANWIDTH="80"),
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    problems = [f"man --warnings: {line}" for line in r.stderr.splitlines()]
    if r.returncode != 0 or "EXAMPLES" not in r.stdout:
        problems.append(f"man -l {man} failed (status {r.returncode})")
    if not problems:
        print(f"ok: man -l renders {len(r.stdout.splitlines())} lines at 80 columns without a warning")
    return problems


def run(command):
    return subprocess.run(command, check=True, stdout=subprocess.PIPE, text=True).stdout


def main():
    mode, hs, man, sample = sys.argv[1:5]
    check = {"choices": check_choices, "json": check_json, "render": check_render}[mode]
    problems = check(hs, man, sample)
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
