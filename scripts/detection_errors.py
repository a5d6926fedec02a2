#!/usr/bin/env python3
"""Why Obj. Rec., Obj. Prec. and Img. are what they are: the detections and pairs behind them.

Reads a VMRD folder, the name of one of its splits and a predictions file
(docs/evaluation.md), keeps the detections at or above the relation threshold and
matches them to the ground truth exactly as `vmrd eval` does for the relation metrics (by the
class list's order, then descending score, then file position; each takes the free ground truth
of its class with the largest IoU above 0.5, falling back to the next). Then it sorts:

- every kept detection: matched an object, or false as a duplicate (its object was taken),
  wrong class (it covers another class's object, IoU > 0.5), mislocalised (its class's best IoU
  is 0.1 to 0.5) or background;
- every ground-truth object: found, or lost to a detection that matched another object, found
  only below the threshold (a detection of its class with IoU > 0.5 but a lower score), taken as
  another class (a kept detection of another class covers it), or missed (no detection of its
  class covers it at any score); and how many are found by size (the square root of the box's
  share of the image: under 0.15, 0.15 to 0.25, 0.25 and over) and by the largest share of the
  box that another object's box covers (at most 20%, 20% to 50%, over 50%); and how many of those
  found only below the threshold have all classes together at or above it (the best score of
  each class among the detections that cover the object, added up): the detector is sure of an
  object there and splits its probability between classes;
- every ground-truth pair (the n(n-1)/2 of Obj. Rec.): right, label wrong, or lost because an
  object was not found; every false pair (Obj. Prec.): label wrong, or holding a false
  detection.

Its Obj. Rec., Obj. Prec. and Img. are those of `vmrd eval` (the same rules), given as counts.
Needs the standard library only. Example (docs/evaluation.md):

  scripts/detection_errors.py test500 all run60b/pred.json [--rel-threshold 0.5]
"""
import json
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import relation_confusion  # noqa: E402 (the same annotation reader and truth rule)

LABELS = ("parent", "child", "none")
VMRD_CLASSES = (
    "box", "banana", "notebook", "screwdriver", "toothpaste", "apple", "stapler", "mobile phone",
    "bottle", "pen", "mouse", "umbrella", "remote controller", "cans", "tape", "knife", "wrench",
    "cup", "charger", "badminton", "wallet", "wrist developer", "glasses", "pliers", "headset",
    "toothbrush", "card", "paper", "towel", "shaver", "watch")
DETECTION_KINDS = ("matched an object", "duplicate", "wrong class", "mislocalised",
                   "background")
OBJECT_KINDS = ("found", "lost to another object's detection", "found only below the threshold",
                "taken as another class", "missed")
SIZE_BANDS = ("under 0.15", "0.15 to 0.25", "0.25 and over", "image size unknown")
COVER_BANDS = ("at most 20%", "20% to 50%", "over 50%")


def fail(message):
    sys.exit("detection_errors.py: " + message)


def name_of(text):
    return " ".join((text or "").split()).lower() if text else ""


def classes_of(root):
    path = os.path.join(root, "classes.txt")
    if not os.path.exists(path):
        return list(VMRD_CLASSES)
    with open(path, encoding="utf-8") as f:
        return [name_of(line) for line in f if line.strip()]


def objects_of(path):
    objects = relation_confusion.objects_of(path)
    for o in objects:
        o["name"] = name_of(o["name"])
    return objects


def image_area(path):
    """Width times height of the annotation's <size>, or None without one."""
    size = ET.parse(path).getroot().find("size")
    try:
        area = int(size.find("width").text) * int(size.find("height").text)
    except (AttributeError, TypeError, ValueError):
        return None
    return area if area > 0 else None


def area(b):
    return (b[2] - b[0] + 1) * (b[3] - b[1] + 1)


def intersection(a, b):
    return (max(min(a[2], b[2]) - max(a[0], b[0]) + 1, 0) *
            max(min(a[3], b[3]) - max(a[1], b[1]) + 1, 0))


def size_band(box, image):
    if image is None:
        return SIZE_BANDS[3]
    side = (area(box) / image) ** 0.5
    return SIZE_BANDS[0] if side < 0.15 else SIZE_BANDS[1] if side < 0.25 else SIZE_BANDS[2]


def cover_band(j, objects):
    box = objects[j]["box"]
    cover = max([intersection(box, g["box"]) / area(box) for k, g in enumerate(objects) if k != j],
                default=0)
    return COVER_BANDS[0] if cover <= 0.2 else COVER_BANDS[1] if cover <= 0.5 else COVER_BANDS[2]


def iou(a, b):
    inter = intersection(a, b)
    return inter / (area(a) + area(b) - inter)


def vector(entry, where):
    if "scores" in entry:
        return [float(v) for v in entry["scores"]]
    if entry.get("label") not in LABELS:
        fail(f"{where}: relations entry with label {entry.get('label')!r}")
    return [1.0 if name == entry["label"] else 0.0 for name in LABELS]


def predicted_labels(image, count, image_id):
    """The predicted label of every unordered pair (s, o), s < o, of detection positions."""
    entries = {}
    for e in image.get("relations", []):
        s, o = e["subject"], e["object"]
        if not (0 <= s < count and 0 <= o < count):
            fail(f"{image_id}: relations entry names detection {max(s, o)} of {count}")
        v = vector(e, image_id)
        if s > o:
            s, o, v = o, s, [v[1], v[0], v[2]]
        entries.setdefault((s, o), []).append(v)
    labels = {}
    for pair, vs in entries.items():
        mean = [sum(v[k] for v in vs) / len(vs) for k in range(3)]
        labels[pair] = max(range(3), key=lambda k: (mean[k], -k))
    return labels


def label_of(labels, s, o):
    """The predicted label of the pair (s, o) of detection positions, in that direction."""
    if s < o:
        return labels.get((s, o), 2)
    label = labels.get((o, s), 2)
    return (1, 0, 2)[label]


def analyse(root, ids, predictions, threshold):
    classes = classes_of(root)
    rank = {name: k for k, name in enumerate(classes)}
    by_id = {image["id"]: image for image in predictions["images"]}
    unknown = sorted(set(by_id) - set(ids))
    if unknown:
        fail(f"predictions name image {unknown[0]}, which is not in the split")
    counts = {
        "detections": dict.fromkeys(DETECTION_KINDS, 0),
        "objects": dict.fromkeys(OBJECT_KINDS, 0),
        "pairs": {"right": 0, "label wrong": 0, "an object not found": 0},
        "false pairs": {"label wrong": 0, "holding a false detection": 0},
        "images": 0, "images right": 0, "images detected right": 0,
        # band -> [found, objects]
        "by size": {band: [0, 0] for band in SIZE_BANDS},
        "by cover": {band: [0, 0] for band in COVER_BANDS},
        "split": 0,
    }
    for image_id in ids:
        annotation = os.path.join(root, "Annotations", image_id + ".xml")
        objects = objects_of(annotation)
        image_pixels = image_area(annotation)
        image = by_id.get(image_id, {})
        detections = image.get("detections", [])
        for d in detections:
            if name_of(d["label"]) not in rank:
                fail(f"{image_id}: detection of class {d['label']!r}, not in the class list")
        kept = [k for k, d in enumerate(detections) if d["score"] >= threshold]
        kept.sort(key=lambda k: (rank[name_of(detections[k]["label"])], -detections[k]["score"], k))
        # Matching (metrics.md, steps 2 and 3).
        match = {}  # detection position -> object position
        taken = set()
        for k in kept:
            d = detections[k]
            candidates = [(iou(d["box"], g["box"]), -j, j) for j, g in enumerate(objects)
                          if g["name"] == name_of(d["label"])]
            for overlap, _, j in sorted(candidates, reverse=True):
                if overlap > 0.5 and j not in taken:
                    match[k] = j
                    taken.add(j)
                    break
        # Detections.
        for k in kept:
            d = detections[k]
            same = [iou(d["box"], g["box"]) for g in objects if g["name"] == name_of(d["label"])]
            other = [iou(d["box"], g["box"]) for g in objects if g["name"] != name_of(d["label"])]
            if k in match:
                kind = "matched an object"
            elif any(v > 0.5 for v in same):
                kind = "duplicate"
            elif any(v > 0.5 for v in other):
                kind = "wrong class"
            elif any(v >= 0.1 for v in same):
                kind = "mislocalised"
            else:
                kind = "background"
            counts["detections"][kind] += 1
        # Objects.
        for j, g in enumerate(objects):
            covering = [k for k, d in enumerate(detections) if iou(d["box"], g["box"]) > 0.5]
            same = [k for k in covering if name_of(detections[k]["label"]) == g["name"]]
            if j in taken:
                kind = "found"
            elif any(k in match for k in same if detections[k]["score"] >= threshold):
                kind = "lost to another object's detection"
            elif same:
                kind = "found only below the threshold"
                # Is the object sure and its class not? The best score of each class among the
                # detections that cover it, added up.
                best = {}
                for k in covering:
                    label = name_of(detections[k]["label"])
                    best[label] = max(best.get(label, 0.0), detections[k]["score"])
                counts["split"] += sum(best.values()) >= threshold
            elif any(detections[k]["score"] >= threshold for k in covering):
                kind = "taken as another class"
            else:
                kind = "missed"
            counts["objects"][kind] += 1
            for table, band in (("by size", size_band(g["box"], image_pixels)),
                                ("by cover", cover_band(j, objects))):
                counts[table][band][0] += kind == "found"
                counts[table][band][1] += 1
        # Pairs (metrics.md, steps 4 and 5).
        n = len(objects)
        ngt = n * (n - 1) // 2
        tp = fp = 0
        if len(kept) >= 2:
            labels = predicted_labels(image, len(detections), image_id)
            for x in range(len(kept)):
                for y in range(x + 1, len(kept)):
                    a, b = kept[x], kept[y]
                    if a in match and b in match:
                        truth = relation_confusion.truth(objects[match[a]], objects[match[b]])
                        right = label_of(labels, a, b) == truth
                        if right:
                            tp += 1
                        else:
                            fp += 1
                            counts["pairs"]["label wrong"] += 1
                            counts["false pairs"]["label wrong"] += 1
                    else:
                        fp += 1
                        counts["false pairs"]["holding a false detection"] += 1
        counts["pairs"]["right"] += tp
        wrong = sum(1 for x in range(len(kept)) for y in range(x + 1, len(kept))
                    if kept[x] in match and kept[y] in match) - tp if len(kept) >= 2 else 0
        counts["pairs"]["an object not found"] += ngt - tp - wrong
        counts["images"] += 1
        counts["images right"] += fp == 0 and tp == ngt
        counts["images detected right"] += len(taken) == n and len(match) == len(kept)
    return counts


def percent(part, whole):
    return f"{100.0 * part / whole:.1f}%" if whole else "-"


def main():
    args = sys.argv[1:]
    threshold = None
    if "--rel-threshold" in args:
        k = args.index("--rel-threshold")
        if k + 1 >= len(args):
            fail("--rel-threshold needs a value")
        try:
            threshold = float(args[k + 1])
        except ValueError:
            fail(f"--rel-threshold {args[k + 1]!r} is not a number")
        del args[k:k + 2]
    if len(args) != 3:
        sys.exit("usage: detection_errors.py ROOT SPLIT PREDICTIONS.json [--rel-threshold X]")
    root, split, path = args
    with open(os.path.join(root, "ImageSets", "Main", split + ".txt"), encoding="utf-8") as f:
        ids = [line.strip() for line in f if line.strip()]
    with open(path, encoding="utf-8") as f:
        predictions = json.load(f)
    if threshold is None:
        threshold = float(predictions.get("relation_score_threshold", 0.5))
    c = analyse(root, ids, predictions, threshold)
    images = c["images"]
    print(f"relation threshold {threshold:g}, {images} image{'' if images == 1 else 's'}")
    for group in ("detections", "objects", "pairs", "false pairs"):
        table = c[group]
        total = sum(table.values())
        title = {"detections": "detections kept", "objects": "ground-truth objects",
                 "pairs": "ground-truth pairs (Obj. Rec.)",
                 "false pairs": "false pairs (Obj. Prec.)"}[group]
        print(f"{title}: {total}")
        for kind, v in table.items():
            print(f"  {kind:<36} {v:>6} {percent(v, total):>6}")
        if group == "objects":
            for table, title in (
                    ("by size", "objects found, by size (the square root of the box's share "
                                "of the image)"),
                    ("by cover", "objects found, by the largest share of the box that another "
                                 "object's box covers")):
                print(title + ":")
                for band, (found, total) in c[table].items():
                    if band == SIZE_BANDS[3] and total == 0:
                        continue
                    print(f"  {band:<36} {found:>6} of {total:>6} {percent(found, total):>6}")
            below = c["objects"]["found only below the threshold"]
            print("found only below the threshold, all classes together at or above it: "
                  f"{c['split']} of {below} ({percent(c['split'], below)})")
    tp = c["pairs"]["right"]
    ngt = sum(c["pairs"].values())
    fp = sum(c["false pairs"].values())
    print(f"Obj. Rec.: {tp} of {ngt} ({percent(tp, ngt)})")
    print(f"Obj. Prec.: {tp} of {tp + fp} ({percent(tp, tp + fp)})")
    print(f"Img.: {c['images right']} of {c['images']} ({percent(c['images right'], c['images'])});"
          f" every object found and no false detection in {c['images detected right']}")


if __name__ == "__main__":
    main()
