#!/usr/bin/env python3
"""scripts/relation_confusion.py: the confusion behind Rel., checked two ways.

Usage: test_relation_confusion.py SCRIPT EVAL_GOLDEN (../shared/fixtures/eval-golden). On the
golden fixture its right / all must be the fixture's rel_accuracy; on a hand-made image its
tables must be exactly the ones worked out below; docs/evaluation.md must show what it prints on
the worked example. Exits non-zero on the first check that fails.
"""
import json
import os
import re
import subprocess
import sys
import tempfile

ANNOTATION = """<annotation><size><width>100</width><height>100</height><depth>3</depth></size>
{objects}</annotation>"""
OBJECT = """<object><name>{name}</name><difficult>0</difficult><bndbox><xmin>{box[0]}</xmin>
<ymin>{box[1]}</ymin><xmax>{box[2]}</xmax><ymax>{box[3]}</ymax></bndbox><index>{index}</index>
<father>{father}</father><children>{children}</children></object>"""


def run(script, root, split, predictions):
    out = subprocess.run([sys.executable, script, root, split, predictions], check=True,
                         capture_output=True, text=True).stdout
    return out


def check(condition, message):
    if not condition:
        sys.exit("FAILED: " + message)


def main():
    script, golden = sys.argv[1], sys.argv[2]
    # The golden fixture: the same Rel. as the evaluator's.
    out = run(script, golden, "test", os.path.join(golden, "predictions.json"))
    m = re.search(r"Rel\.: (\d+) right of (\d+) pairs", out)
    check(m is not None, "no Rel. line in:\n" + out)
    with open(os.path.join(golden, "expected-metrics.json"), encoding="utf-8") as f:
        expected = json.load(f)["rel_accuracy"]
    check(abs(int(m[1]) / int(m[2]) - expected) < 1e-12,
          f"{m[1]} / {m[2]} is not the golden rel_accuracy {expected}")

    # One image: object 2 rests on object 1 (their boxes overlap), object 3 apart. Predictions:
    # (2, 1) as scores, counted for (1, 2) swapped: parent, right; (1, 3) "child" and (3, 1)
    # "child", averaged to a tie of parent and child: parent (the earlier), wrong; (2, 3) no
    # entry: none, right. A second image of two objects apart, with no gt_relations: none,
    # right.
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "Annotations"))
        objects = [
            OBJECT.format(name="box", box=[0, 0, 10, 10], index=1, father="",
                          children="<num>2</num>"),
            OBJECT.format(name="cup", box=[5, 5, 20, 20], index=2, father="<num>1</num>",
                          children=""),
            OBJECT.format(name="pen", box=[30, 30, 40, 40], index=3, father="", children=""),
        ]
        with open(os.path.join(root, "Annotations", "a.xml"), "w", encoding="utf-8") as f:
            f.write(ANNOTATION.format(objects="\n".join(objects)))
        with open(os.path.join(root, "Annotations", "b.xml"), "w", encoding="utf-8") as f:
            f.write(ANNOTATION.format(objects="\n".join(objects[1:])))
        os.makedirs(os.path.join(root, "ImageSets", "Main"))
        with open(os.path.join(root, "ImageSets", "Main", "both.txt"), "w") as f:
            f.write("a\nb\n")
        predictions = {"format": "vmrd-predictions", "version": 1, "images": [
            {"id": "a", "detections": [], "gt_relations": [
                {"subject": 2, "object": 1, "scores": [0.1, 0.8, 0.1]},
                {"subject": 1, "object": 3, "label": "child"},
                {"subject": 3, "object": 1, "label": "child"}]},
            {"id": "b", "detections": []}]}
        path = os.path.join(root, "pred.json")
        with open(path, "w", encoding="utf-8") as f:
            json.dump(predictions, f)
        out = run(script, root, "both", path)
    want = """overlapping: 1 pairs, 100.0% right
   truth \\ predicted  parent   child    none
              parent       1       0       0
               child       0       0       0
                none       0       0       0
apart: 3 pairs, 66.7% right
   truth \\ predicted  parent   child    none
              parent       0       0       0
               child       0       0       0
                none       1       0       2
Rel.: 3 right of 4 pairs (75.00%)
"""
    check(out == want, "the hand-made image gave:\n" + out + "instead of:\n" + want)

    # docs/evaluation.md shows its output on the worked example, run from the source folder.
    source = os.path.dirname(os.path.dirname(os.path.abspath(script)))
    command = ("scripts/relation_confusion.py tests/data/eval-example test "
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
    print("relation_confusion: golden, hand-made and documented cases agree")


if __name__ == "__main__":
    main()
