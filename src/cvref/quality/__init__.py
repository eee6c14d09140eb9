"""Image quality measures: MSE, RMSE and PSNR."""

from cvref.quality._metrics import mse, psnr, rmse

__all__ = ["mse", "psnr", "rmse"]
