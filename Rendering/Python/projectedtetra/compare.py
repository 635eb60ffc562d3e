"""Image comparison as README.md ("the exact image") defines it: RMSE, PSNR
(peak 1 on RGB in [0, 1]) and the largest per-pixel, per-channel error; and the
steps that make two images comparable: rounding to 8 bits as a window stores
them, compositing a premultiplied image over its background.

    from projectedtetra import compare
    d = compare.Difference(window_rgb, compare.to_8bit(reference_rgba[..., :3]))
    print(d.psnr, d.rmse, d.max)

Images are numpy arrays H x W x C: 8-bit (any integer type, values / 255) or float in [0, 1].
"""
import math

import numpy as np


def to_8bit(rgb):
    """Float RGB in [0, 1] as an 8-bit window stores it: clamped, rounded to the nearest step."""
    return np.round(np.clip(rgb, 0.0, 1.0) * 255.0).astype(np.uint8)


def composite(rgba, background):
    """Premultiplied RGBA over `background` (an RGB triple, or H x W x 3 where what lies behind
    varies per pixel, e.g. opaque geometry's colour): RGB = C + (1 - A) * background."""
    return rgba[..., :3] + (1.0 - rgba[..., 3:4]) * np.asarray(background)


def psnr(rmse):
    """PSNR in dB for peak 1; infinite for identical images."""
    return float("inf") if rmse == 0 else 20.0 * math.log10(1.0 / rmse)


def scale_of(image):
    """What the values of `image` are divided by to lie in [0, 1]: 255 for integer (8-bit)
    images, 1 for float ones."""
    return 255.0 if np.issubdtype(np.asarray(image).dtype, np.integer) else 1.0


class Difference:
    """image against reference (same shape, both 8-bit or both float), in units of [0, 1].

    rmse: root mean square over every pixel and channel; psnr: in dB, peak 1 (inf when
    identical); max: the largest error of any pixel and channel; per_pixel: H x W, each
    pixel's largest error over its channels.
    """

    def __init__(self, image, reference):
        scale = scale_of(image)
        if scale != scale_of(reference):
            raise ValueError("compare an 8-bit image with an 8-bit one, a float with a float")
        if np.shape(image) != np.shape(reference):
            raise ValueError("images of shapes %s and %s" % (np.shape(image), np.shape(reference)))
        self.error = np.abs(np.asarray(image, dtype=np.float64)
                            - np.asarray(reference, dtype=np.float64)) / scale
        self.rmse = float(np.sqrt(np.mean(self.error ** 2)))
        self.psnr = psnr(self.rmse)
        self.max = float(self.error.max())
        self.per_pixel = self.error.max(axis=2) if self.error.ndim == 3 else self.error

    def pixels_at_least(self, threshold):
        """How many pixels are off by `threshold` or more in some channel."""
        return int(np.count_nonzero(self.per_pixel >= threshold))

    def fraction_over(self, threshold):
        """The share of the pixels off by more than `threshold` in some channel."""
        return float((self.per_pixel > threshold).mean())

    def worst_pixel(self):
        """(row, column) of the pixel with the largest error (the first if several)."""
        return tuple(int(v) for v in np.unravel_index(np.argmax(self.per_pixel),
                                                       self.per_pixel.shape))


def error_image(image, reference, gain=10):
    """8-bit |image - reference| x gain, clamped at 255: where two 8-bit images differ, for
    the eye."""
    d = np.abs(image.astype(np.int32) - reference.astype(np.int32)) * gain
    return np.clip(d, 0, 255).astype(np.uint8)
