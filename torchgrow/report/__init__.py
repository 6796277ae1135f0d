"""The results page, built from run summaries and never typed in (thesis chapters 6-8).

* ``claims``: the one table of the thesis' claims (section, words, numbers) that the
  page, ``tests/test_reproductions.py`` and the experiment configs' comments read;
* ``page``: ``write_page`` and ``write_block``, what ``scripts/results.py`` calls;
* ``experiments``: one experiment's section; ``modules``, ``strides``, ``gaits``,
  ``legs``, ``notes`` (the ES and placement in words): its parts;
* ``baselines`` and ``speed``: the comparison and engine-speed sections.
"""
