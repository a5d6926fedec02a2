#!/usr/bin/env python3
"""How far box geometry alone goes in predicting manipulation relations.

Trains a small MLP (two hidden layers of 128, Adam) on the geometry of every ordered pair of
ground-truth boxes of a VMRD folder (the 16 numbers of vmrn's pair_geometry) and reports the
relation accuracy and cross entropy on another folder, next to the share of "none" pairs.
Needs python3-numpy only. Example (docs/results.md):

  scripts/geometry_baseline.py train5k test500
"""
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

PARENT, CHILD, NONE = 0, 1, 2  # of the subject with respect to the object, as op2l.hpp


def pairs_of(root):
    features, labels = [], []
    folder = os.path.join(root, "Annotations")
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".xml"):
            continue
        tree = ET.parse(os.path.join(folder, name)).getroot()
        width = float(tree.find("size/width").text)
        height = float(tree.find("size/height").text)
        objects = []
        for o in tree.findall("object"):
            b = o.find("bndbox")
            x0, y0, x1, y1 = (float(b.find(k).text) for k in ("xmin", "ymin", "xmax", "ymax"))
            box = [x0 / width, y0 / height, x1 / width, y1 / height]
            fathers = {n.text for n in o.find("father").findall("num")}
            children = {n.text for n in o.find("children").findall("num")}
            objects.append((o.find("index").text, box, fathers, children))
        for si, s, s_fathers, s_children in objects:
            for oi, o, _, _ in objects:
                if si == oi:
                    continue
                label = PARENT if oi in s_children else CHILD if oi in s_fathers else NONE
                area_s = max((s[2] - s[0]) * (s[3] - s[1]), 1e-6)
                area_o = max((o[2] - o[0]) * (o[3] - o[1]), 1e-6)
                iw = max(0.0, min(s[2], o[2]) - max(s[0], o[0]))
                ih = max(0.0, min(s[3], o[3]) - max(s[1], o[1]))
                inter = iw * ih
                ratio = min(4.0, max(-4.0, math.log(area_s / area_o)))
                features.append(s + o + [a - b for a, b in zip(s, o)] +
                                [ratio, inter / area_s, inter / area_o,
                                 inter / (area_s + area_o - inter)])
                labels.append(label)
    return np.array(features), np.array(labels)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: geometry_baseline.py TRAIN_ROOT TEST_ROOT")
    x_train, y_train = pairs_of(sys.argv[1])
    x_test, y_test = pairs_of(sys.argv[2])
    mean, std = x_train.mean(0), x_train.std(0) + 1e-9
    x_train, x_test = (x_train - mean) / std, (x_test - mean) / std
    rng = np.random.default_rng(0)
    sizes = [x_train.shape[1], 128, 128, 3]
    params = []
    for fan_in, fan_out in zip(sizes, sizes[1:]):
        params += [rng.normal(0, 1 / math.sqrt(fan_in), (fan_in, fan_out)), np.zeros(fan_out)]
    m = [np.zeros_like(p) for p in params]
    v = [np.zeros_like(p) for p in params]

    def forward(x):
        a1 = np.maximum(0, x @ params[0] + params[1])
        a2 = np.maximum(0, a1 @ params[2] + params[3])
        z = a2 @ params[4] + params[5]
        z -= z.max(1, keepdims=True)
        p = np.exp(z)
        return a1, a2, p / p.sum(1, keepdims=True)

    for step in range(1, 1501):
        batch = rng.integers(0, len(x_train), 2048)
        x, y = x_train[batch], y_train[batch]
        a1, a2, p = forward(x)
        g = p.copy()
        g[np.arange(len(y)), y] -= 1
        g /= len(y)
        g2 = (g @ params[4].T) * (a2 > 0)
        g1 = (g2 @ params[2].T) * (a1 > 0)
        grads = [x.T @ g1, g1.sum(0), a1.T @ g2, g2.sum(0), a2.T @ g, g.sum(0)]
        for k, grad in enumerate(grads):
            m[k] = 0.9 * m[k] + 0.1 * grad
            v[k] = 0.999 * v[k] + 0.001 * grad * grad
            params[k] -= 1e-3 * (m[k] / (1 - 0.9**step)) / (np.sqrt(v[k] / (1 - 0.999**step)) + 1e-8)
    for name, x, y in (("train", x_train, y_train), ("test", x_test, y_test)):
        p = forward(x)[2]
        loss = -np.log(p[np.arange(len(y)), y] + 1e-12).mean()
        accuracy = (p.argmax(1) == y).mean()
        print(f"{name}: {len(y)} ordered pairs, accuracy {100 * accuracy:.1f}%, "
              f"cross entropy {loss:.3f}, none {100 * (y == NONE).mean():.1f}%")


if __name__ == "__main__":
    main()
