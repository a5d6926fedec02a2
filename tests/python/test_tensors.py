#!/usr/bin/env python3
"""vmrd export-tensors read from Python: h5py and numpy see the schema of docs/tensors.md.

Usage: test_tensors.py VMRD_EXE SAMPLE_ROOT (the bundled tests/data/sample). Exits non-zero on
the first check that fails.
"""
import os
import subprocess
import sys
import tempfile

try:
    import h5py
    import numpy as np
except ImportError:
    # A python3 first on PATH (pyenv, a venv) without Debian's python3-h5py: use the system's.
    if os.path.realpath(sys.executable) != os.path.realpath("/usr/bin/python3") and \
            os.path.exists("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    raise


def main():
    exe, root = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "sample.h5")
        subprocess.run([exe, "export-tensors", root, "--split", "trainval", "--size", "64",
                        "-o", out, "--compress"], check=True)
        with open(os.path.join(root, "ImageSets", "Main", "trainval.txt")) as f:
            ids = [line.strip() for line in f if line.strip()]
        with h5py.File(out, "r") as h5:
            n = len(ids)
            assert h5.attrs["format"] == "vmrd-tensors", h5.attrs["format"]
            assert int(h5.attrs["format_version"]) == 1
            assert int(h5.attrs["image_size"]) == 64
            assert h5.attrs["split"] == "trainval"
            classes = [str(c) for c in h5.attrs["class_names"]]
            assert len(classes) == 31 and classes[0] == "box", classes[:3]

            images = h5["images"]
            assert images.shape == (n, 64, 64, 3) and images.dtype == np.uint8, images.shape
            assert images.chunks == (1, 64, 64, 3), images.chunks
            assert images[0].max() > 0
            assert [s.decode() for s in h5["ids"][:]] == ids

            for name in ("object_offsets", "relation_offsets", "grasp_offsets"):
                offsets = h5[name][:]
                assert offsets.dtype == np.int64 and offsets.shape == (n + 1,), name
                assert offsets[0] == 0 and np.all(np.diff(offsets) >= 0), name
            oo = h5["object_offsets"][:]
            ro = h5["relation_offsets"][:]
            go = h5["grasp_offsets"][:]
            m = int(oo[-1])
            assert h5["boxes"].shape == (m, 4) and h5["boxes"].dtype == np.float32
            assert h5["classes"].shape == (m,) and h5["classes"].dtype == np.int32
            assert h5["indices"].shape == (m,) and h5["indices"].dtype == np.int32
            assert h5["difficult"].shape == (m,) and h5["difficult"].dtype == np.uint8
            assert h5["relations"].dtype == np.int8 and h5["relations"].shape == (int(ro[-1]),)
            assert np.all(np.diff(ro) == np.diff(oo) ** 2)
            assert h5["grasps"].shape == (int(go[-1]), 4, 2)
            assert h5["grasps"].dtype == np.float32
            assert int(go[-1]) > 0

            # Image 00001 (640x480): the pen at 150 220 360 245 is its first object, node 3, and
            # rests on the notebook (node 1), its second object.
            k = ids.index("00001")
            assert h5["widths"][k] == 640 and h5["heights"][k] == 480
            a, b = int(oo[k]), int(oo[k + 1])
            box = h5["boxes"][a]
            expected = np.array([149 / 640, 219 / 480, 360 / 640, 245 / 480], dtype=np.float32)
            assert np.array_equal(box, expected), (box, expected)
            assert classes[h5["classes"][a]] == "pen"
            assert h5["indices"][a] == 3 and h5["indices"][a + 1] == 1
            count = b - a
            rel = h5["relations"][int(ro[k]):int(ro[k + 1])].reshape(count, count)
            assert np.all(np.diag(rel) == 0)
            assert rel[0, 1] == 2 and rel[1, 0] == 1, rel  # pen: child of the notebook
            assert np.all((rel >= 0) & (rel <= 3))
            boxes = h5["boxes"][:]
            assert np.all(boxes[:, 0] < boxes[:, 2]) and np.all(boxes[:, 1] < boxes[:, 3])
            assert np.all((boxes >= 0) & (boxes <= 1))
    print("ok")


if __name__ == "__main__":
    main()
