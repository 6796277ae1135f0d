"""One growth run from a config to its run directory, and what watches it.

* ``runner``: ``grow``, the run: open (validate or resume), grow, finish;
* ``checkpoint``: the whole growth state saved and resumed to the same bytes;
* ``dashboard``: TensorBoard scalars and hyperparameters;
* ``progress``: the console lines;
* ``resources``: the memory a run will need, asked before it starts.
"""

from torchgrow.run.runner import RunError, grow

__all__ = ["RunError", "grow"]
