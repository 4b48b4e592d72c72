"""The figures of tools/plot.py, one job per module:

  errors.py          InputError, the bad-input error naming the file (and line)
  style.py           the Agg backend, resolution and colormap; Writer, which saves and lists figures
  tables.py          CSV reading (header row, '' = missing) and column checks
  quantities.py      centred sums and means, Edie's space-mean speed
  time_axis.py       clock-time ticks and labels, the time extent of a trace's rows
  learning_curve.py  learning_curve.png (one run) and compare.png (several runs)
  eval_bars.py       comparison.png, the evaluation table as bars with 95 % intervals
  day.py             day.png (speed, vehicles, VHT over the day) and actions_<label>.png
  timespace.py       timespace_<label>.png, timespace_all.png and painter.png
  run_mode.py        `plot.py RUN_DIR`: which files of a run directory give which figures
  compare_mode.py    `plot.py compare DIR...`: the learning curves of several runs

numpy and matplotlib are needed to import any module but errors.py.
"""
