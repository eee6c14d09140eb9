"""A deliberately wrong cv2 port, for testing ``cvref conform --candidate``: its LUT
is off by one, and it has no other function."""

import numpy as np


def LUT(src, lut):
    out = np.asarray(lut).reshape(-1)[src]
    return (out.astype(np.int64) + 1).astype(out.dtype)
