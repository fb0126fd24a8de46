#!/usr/bin/python3
"""A recognizer for the twin's scenarios, in Python: colour histograms and HOG, nearest class mean.

It speaks the recognizer protocol of docs/recognizer-protocol.md: one JSON object per line on
stdin, one reply per line on stdout (flushed), crops as PNG files the twin names. It learns on the
fly: `teach` adds the crops to the label's running mean, `forget` drops a label, `classify`
answers with the label whose mean is closest (cosine) to the crop's features. Use it with

    recognizer: {command: [examples/recognizers/colour_histogram.py]}

in a scenario file, or `icub-twin run FILE --recognizer-command examples/recognizers/colour_histogram.py`.
Needs Debian's python3-opencv and python3-numpy.
"""
import json
import sys

import cv2
import numpy as np

HOG = cv2.HOGDescriptor((64, 64), (16, 16), (8, 8), (8, 8), 9)


def features(path):
    image = cv2.imread(path, cv2.IMREAD_COLOR)
    if image is None:
        raise ValueError("cannot read the crop " + path)
    hsv = cv2.cvtColor(image, cv2.COLOR_BGR2HSV)
    histogram = cv2.calcHist([hsv], [0, 1, 2], None, [8, 4, 4], [0, 180, 0, 256, 0, 256]).ravel()
    histogram = np.sqrt(histogram / max(histogram.sum(), 1.0))  # Hellinger: unit L2 norm
    grey = cv2.resize(cv2.cvtColor(image, cv2.COLOR_BGR2GRAY), (64, 64))
    shape = HOG.compute(grey).ravel()
    shape = shape / max(np.linalg.norm(shape), 1e-9)
    return np.concatenate([histogram, shape]).astype(np.float64)


class NearestClassMean:
    def __init__(self):
        self.sums = {}  # label -> sum of feature vectors
        self.counts = {}

    def teach(self, label, paths):
        for path in paths:
            f = features(path)
            self.sums[label] = self.sums.get(label, 0) + f
            self.counts[label] = self.counts.get(label, 0) + 1

    def forget(self, label):
        if label == "all":
            self.sums.clear()
            self.counts.clear()
        else:
            self.sums.pop(label, None)
            self.counts.pop(label, None)

    def classify(self, path):
        if len(self.sums) < 2:
            return None, {}, None
        f = features(path)
        similarities = {}
        for label, total in self.sums.items():
            mean = total / self.counts[label]
            similarities[label] = float(f @ mean / max(np.linalg.norm(mean) * np.linalg.norm(f), 1e-9))
        best = max(similarities, key=similarities.get)
        return best, similarities, f


def main():
    model = NearestClassMean()
    for line in sys.stdin:
        request = json.loads(line)
        reply = {"id": request.get("id"), "ok": True}
        try:
            op = request["op"]
            if op == "hello":
                reply.update(protocol=1, name="colour-histogram-hog", version="1.0",
                             settings={"features": "HSV 8x4x4 + HOG 64x64", "model": "nearest class mean"})
            elif op == "teach":
                model.teach(request["label"], request["crops"])
            elif op == "forget":
                model.forget(request["label"])
            elif op == "classify":
                label, scores, f = model.classify(request["crop"])
                reply["label"] = label
                if label is not None:
                    reply["scores"] = scores
                    reply["representation"] = f.tolist()
            elif op != "bye":
                raise ValueError("unknown op " + op)
        except Exception as error:  # the twin reports it, naming the request
            reply = {"id": request.get("id"), "ok": False, "error": str(error)}
        sys.stdout.write(json.dumps(reply) + "\n")
        sys.stdout.flush()
        if request.get("op") == "bye":
            break


if __name__ == "__main__":
    main()
