#!/usr/bin/env python3
"""Writes tests/data/sample: the project's own small VMRD dataset (8 table-top scenes).

Annotations, grasp files and splits are written by this script; the images are flat drawings of
the boxes, bottom objects first, made with ImageMagick's `convert` (needed only to regenerate
the images; the committed files are what the tests use). Run from the repository root:
    python3 tests/data/make_sample.py
"""
import os
import subprocess

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "sample")
W, H = 640, 480

# Each scene: objects as (index, class, (xmin, ymin, xmax, ymax), [indices it rests on]).
# Listed bottom first (drawing order); the file order is shuffled below so that <index> is not
# the position in the file.
SCENES = {
    "00001": [  # a pen on a notebook, an apple beside it
        (1, "notebook", (120, 140, 380, 330), []),
        (2, "apple", (440, 200, 530, 290), []),
        (3, "pen", (150, 220, 360, 245), [1]),
    ],
    "00002": [  # a notebook lying across two boxes, a phone on the notebook
        (1, "box", (60, 180, 250, 400), []),
        (2, "box", (330, 170, 540, 410), []),
        (3, "notebook", (150, 120, 440, 300), [1, 2]),
        (4, "mobile phone", (250, 150, 330, 260), [3]),
    ],
    "00003": [  # a stack of three: tape on a wallet on a box; a cup stands apart
        (1, "box", (200, 150, 460, 420), []),
        (2, "wallet", (250, 200, 400, 330), [1]),
        (3, "tape", (290, 230, 360, 300), [2]),
        (4, "cup", (500, 60, 600, 180), []),
    ],
    "00004": [  # side by side, touching, no relation; a screwdriver across both
        (1, "toothpaste", (100, 200, 320, 260), []),
        (2, "towel", (320, 160, 540, 340), []),
        (3, "screwdriver", (240, 230, 420, 255), [1, 2]),
    ],
    "00005": [  # five objects, two stacks
        (6, "paper", (40, 40, 330, 300), []),
        (2, "stapler", (80, 90, 240, 160), [6]),
        (9, "glasses", (120, 200, 280, 270), [6]),
        (4, "bottle", (400, 80, 500, 420), []),
        (5, "knife", (360, 330, 600, 360), []),
        (7, "card", (150, 215, 210, 255), [9]),
    ],
    "00006": [  # nothing rests on anything
        (1, "banana", (60, 300, 260, 380), []),
        (2, "mouse", (320, 280, 400, 380), []),
        (3, "remote controller", (440, 120, 520, 400), []),
    ],
    "00007": [  # a towel under a headset under a charger; pliers and a wrench
        (1, "towel", (100, 100, 500, 400), []),
        (2, "headset", (180, 150, 380, 330), [1]),
        (3, "charger", (250, 200, 310, 260), [2]),
        (4, "pliers", (520, 60, 620, 250), []),
        (5, "wrench", (520, 280, 630, 440), []),
    ],
    "00008": [  # a toothbrush across a cup and a can, a watch on the toothbrush, a shaver apart
        (1, "cup", (120, 200, 240, 360), []),
        (2, "cans", (300, 200, 410, 360), []),
        (3, "toothbrush", (150, 250, 390, 275), [1, 2]),
        (4, "shaver", (460, 150, 540, 330), []),
        (5, "watch", (250, 240, 300, 290), [3], ),
    ],
}

COLOURS = ["#c0392b", "#2980b9", "#27ae60", "#8e44ad", "#d35400", "#16a085", "#f1c40f", "#7f8c8d"]
ORDER = [2, 0, 3, 1, 5, 4, 6]  # file order: a permutation applied to each scene (cut to length)


def annotation_xml(sid, objects):
    children = {o[0]: [] for o in objects}
    for idx, _, _, parents in objects:
        for p in parents:
            children[p].append(idx)
    order = [i for i in ORDER if i < len(objects)]
    lines = ["<annotation>", "\t<folder>VMRD</folder>", f"\t<filename>{sid}.jpg</filename>",
             "\t<size>", f"\t\t<width>{W}</width>", f"\t\t<height>{H}</height>",
             "\t\t<depth>3</depth>", "\t</size>"]
    for k in order:
        idx, name, (x1, y1, x2, y2), parents = objects[k]
        lines += ["\t<object>", f"\t\t<name>{name}</name>", "\t\t<pose>Unspecified</pose>",
                  "\t\t<truncated>0</truncated>", "\t\t<difficult>0</difficult>", "\t\t<bndbox>",
                  f"\t\t\t<xmin>{x1}</xmin>", f"\t\t\t<ymin>{y1}</ymin>",
                  f"\t\t\t<xmax>{x2}</xmax>", f"\t\t\t<ymax>{y2}</ymax>", "\t\t</bndbox>",
                  f"\t\t<index>{idx}</index>",
                  "\t\t<father>" + "".join(f"<num>{p}</num>" for p in parents) + "</father>",
                  "\t\t<children>" + "".join(f"<num>{c}</num>" for c in sorted(children[idx]))
                  + "</children>",
                  "\t</object>"]
    lines.append("</annotation>")
    return "\n".join(lines) + "\n"


def grasps(objects):
    out = []
    for idx, _, (x1, y1, x2, y2), _ in objects:
        cx, cy = (x1 + x2) / 2, (y1 + y2) / 2
        w, h = min(30.0, (x2 - x1) / 2), 10.0
        out.append(f"{cx - w / 2:.1f} {cy - h / 2:.1f} {cx + w / 2:.1f} {cy - h / 2:.1f} "
                   f"{cx + w / 2:.1f} {cy + h / 2:.1f} {cx - w / 2:.1f} {cy + h / 2:.1f} {idx}")
    return "\n".join(out) + "\n"


def main():
    for sub in ["Annotations", "JPEGImages", "Grasps", "ImageSets/Main"]:
        os.makedirs(os.path.join(ROOT, sub), exist_ok=True)
    for sid, objects in SCENES.items():
        with open(os.path.join(ROOT, "Annotations", sid + ".xml"), "w") as f:
            f.write(annotation_xml(sid, objects))
        with open(os.path.join(ROOT, "Grasps", sid + ".txt"), "w") as f:
            f.write(grasps(objects))
        draw = []
        for k, (_, name, (x1, y1, x2, y2), _) in enumerate(objects):
            # Boxes are 1-based inclusive; ImageMagick pixels are 0-based.
            draw += ["-fill", COLOURS[k % len(COLOURS)], "-stroke", "black", "-draw",
                     f"rectangle {x1 - 1},{y1 - 1} {x2 - 1},{y2 - 1}",
                     "-stroke", "none", "-fill", "white", "-draw",
                     f"text {x1 + 3},{y1 + 14} '{name}'"]
        subprocess.run(["convert", "-size", f"{W}x{H}", "xc:#e8dcc8", *draw, "-quality", "85",
                        os.path.join(ROOT, "JPEGImages", sid + ".jpg")], check=True)
    ids = sorted(SCENES)
    with open(os.path.join(ROOT, "ImageSets/Main/trainval.txt"), "w") as f:
        f.write("\n".join(ids[:7]) + "\n")
    with open(os.path.join(ROOT, "ImageSets/Main/test.txt"), "w") as f:
        f.write(ids[7] + "\n")


if __name__ == "__main__":
    main()
