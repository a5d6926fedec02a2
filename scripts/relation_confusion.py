#!/usr/bin/env python3
"""Which relations a model gets wrong on ground-truth boxes: the confusion behind Rel.

Reads a VMRD folder, the name of one of its splits and a predictions file
(docs/evaluation.md), and counts every unordered pair of ground-truth objects (i, j) of
the split's images, i before j in the annotation, by its true label and its predicted one,
exactly as `vmrd eval` does for Rel.: entries in either direction, averaged, the largest
component (parent, child, none on ties), none where a pair has no entry (also in an image the
file has no `gt_relations` for). The pairs are split by whether their boxes overlap (the +1
pixel convention of metrics.md). Needs the standard library only. Example (docs/results.md):

  scripts/relation_confusion.py test500 all run60a/pred.json
"""
import json
import os
import sys
import xml.etree.ElementTree as ET

LABELS = ("parent", "child", "none")
HEADER = "truth \\ predicted"


def objects_of(path):
    root = ET.parse(path).getroot()
    objects = []
    for o in root.findall("object"):
        box = o.find("bndbox")
        objects.append({
            "name": o.find("name").text or "",
            "index": int(o.find("index").text),
            "box": [float(box.find(k).text) for k in ("xmin", "ymin", "xmax", "ymax")],
            "father": {int(n.text) for n in o.findall("father/num")},
            "children": {int(n.text) for n in o.findall("children/num")},
        })
    return objects


def truth(a, b):
    if b["index"] in a["children"]:
        return 0
    if b["index"] in a["father"]:
        return 1
    return 2


def vector(entry, image_id):
    if "scores" in entry:
        return [float(v) for v in entry["scores"]]
    if entry.get("label") not in LABELS:
        sys.exit(f"{image_id}: gt_relations entry with label {entry.get('label')!r}")
    return [1.0 if name == entry["label"] else 0.0 for name in LABELS]


def predicted(entries):
    if not entries:
        return 2
    mean = [sum(v[k] for v in entries) / len(entries) for k in range(3)]
    return max(range(3), key=lambda k: (mean[k], -k))


def overlap(a, b):
    iw = min(a[2], b[2]) - max(a[0], b[0]) + 1
    ih = min(a[3], b[3]) - max(a[1], b[1]) + 1
    return iw > 0 and ih > 0


def confusion(root, ids, predictions):
    by_id = {image["id"]: image for image in predictions["images"]}
    unknown = sorted(set(by_id) - set(ids))
    if unknown:
        sys.exit(f"predictions name image {unknown[0]}, which is not in the split")
    if not any("gt_relations" in image for image in by_id.values()):
        sys.exit("no image of the predictions has gt_relations: Rel. is not defined")
    counts = {group: [[0] * 3 for _ in range(3)] for group in ("overlapping", "apart")}
    for image_id in ids:
        objects = objects_of(os.path.join(root, "Annotations", image_id + ".xml"))
        position = {o["index"]: k for k, o in enumerate(objects)}
        entries = {}
        for e in by_id.get(image_id, {}).get("gt_relations", []):
            if e["subject"] not in position or e["object"] not in position:
                sys.exit(f"{image_id}: gt_relations names an index no object has")
            s, o = position[e["subject"]], position[e["object"]]
            v = vector(e, image_id)
            if s > o:
                s, o, v = o, s, [v[1], v[0], v[2]]
            entries.setdefault((s, o), []).append(v)
        for i in range(len(objects)):
            for j in range(i + 1, len(objects)):
                a, b = objects[i], objects[j]
                group = "overlapping" if overlap(a["box"], b["box"]) else "apart"
                counts[group][truth(a, b)][predicted(entries.get((i, j)))] += 1
    return counts


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: relation_confusion.py ROOT SPLIT PREDICTIONS.json")
    root, split, path = sys.argv[1:]
    with open(os.path.join(root, "ImageSets", "Main", split + ".txt"), encoding="utf-8") as f:
        ids = [line.strip() for line in f if line.strip()]
    with open(path, encoding="utf-8") as f:
        counts = confusion(root, ids, json.load(f))
    total = right = 0
    for group, table in counts.items():
        pairs = sum(map(sum, table))
        correct = sum(table[k][k] for k in range(3))
        total, right = total + pairs, right + correct
        share = f"{100.0 * correct / pairs:.1f}% right" if pairs else "no pairs"
        print(f"{group}: {pairs} pairs, {share}")
        print("  " + f"{HEADER:>18} " + " ".join(f"{name:>7}" for name in LABELS))
        for k, name in enumerate(LABELS):
            print(f"  {name:>18} " + " ".join(f"{v:>7}" for v in table[k]))
    print(f"Rel.: {right} right of {total} pairs" +
          (f" ({100.0 * right / total:.2f}%)" if total else ""))


if __name__ == "__main__":
    main()
