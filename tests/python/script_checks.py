"""What the tests of scripts/*.py share: the annotation templates of hand-made images, the
check that stops at the first failure, and the check that docs/evaluation.md shows what a
script prints on the worked example (tests/data/eval-example)."""
import os
import subprocess
import sys

ANNOTATION = """<annotation><size><width>100</width><height>100</height><depth>3</depth></size>
{objects}</annotation>"""
OBJECT = """<object><name>{name}</name><difficult>0</difficult><bndbox><xmin>{box[0]}</xmin>
<ymin>{box[1]}</ymin><xmax>{box[2]}</xmax><ymax>{box[3]}</ymax></bndbox><index>{index}</index>
<father>{father}</father><children>{children}</children></object>"""


def obj(name, box, index, father=(), children=()):
    """One <object> of a hand-made annotation; father and children are <index> values."""
    return OBJECT.format(name=name, box=box, index=index,
                         father="".join(f"<num>{n}</num>" for n in father),
                         children="".join(f"<num>{n}</num>" for n in children))


def check(condition, message):
    if not condition:
        sys.exit("FAILED: " + message)


def check_documented_output(script):
    """docs/evaluation.md's block marked `<!-- output of: scripts/NAME tests/data/eval-example
    test tests/data/eval-example/predictions.json -->` must be what SCRIPT prints there, run
    from the source folder (the folder above SCRIPT's)."""
    source = os.path.dirname(os.path.dirname(os.path.abspath(script)))
    command = ("scripts/" + os.path.basename(script) + " tests/data/eval-example test "
               "tests/data/eval-example/predictions.json")
    with open(os.path.join(source, "docs", "evaluation.md"), encoding="utf-8") as f:
        page = f.read()
    marker = "<!-- output of: " + command + " -->\n```\n"
    check(marker in page, "docs/evaluation.md has no block for: " + command)
    begin = page.index(marker) + len(marker)
    shown = page[begin:page.index("```\n", begin)]
    printed = subprocess.run([sys.executable] + command.split(), cwd=source, check=True,
                             capture_output=True, text=True).stdout
    check(printed == shown, "docs/evaluation.md shows:\n" + shown + "but the script prints:\n" +
          printed)
