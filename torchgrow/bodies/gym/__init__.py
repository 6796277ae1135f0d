"""Gymnasium's environments reproduced on torchgrow's batched physics (``torchgrow[gym]``): ``locomotion``."""
