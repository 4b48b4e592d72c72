"""CSV reading for the figures: a header row, one value per column, an empty cell = missing
value (NaN); every error names the file and the line or column."""

import csv
import math
import os
import re

import numpy as np

from plots.errors import InputError


class Table:
    def __init__(self, path, columns, numeric, text):
        self.path = path
        self.columns = columns
        self.numeric = numeric  # name -> np.ndarray of float (NaN = missing)
        self.text = text  # name -> list of str
        self.rows = len(next(iter(numeric.values()))) if numeric else len(next(iter(text.values())))

    def has(self, name):
        """True when the column exists and holds at least one finite value."""
        v = self.numeric.get(name)
        return v is not None and bool(np.isfinite(v).any())

    def col(self, name):
        return self.numeric.get(name)


def read_csv(path, required=(), text_columns=()):
    """Reads a CSV with a header row. Numeric columns become float arrays ('' -> NaN)."""
    if not os.path.exists(path):
        raise InputError(f"{path}: file not found")
    if not os.path.isfile(path):
        raise InputError(f"{path}: not a regular file")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            lines = []
            for row in reader:
                lines.append((reader.line_num, row))
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a UTF-8 text CSV file")
    except csv.Error as e:
        raise InputError(f"{path}: malformed CSV ({e})")
    except OSError as e:
        raise InputError(f"{path}: cannot read ({e.strerror})")
    lines = [(n, r) for n, r in lines if any(c.strip() for c in r)]
    if not lines:
        raise InputError(f"{path}: empty file, expected a header row")
    header = [h.strip() for h in lines[0][1]]
    if any(not h for h in header):
        raise InputError(f"{path} line {lines[0][0]}: empty column name in the header")
    dup = sorted({h for h in header if header.count(h) > 1})
    if dup:
        raise InputError(f"{path} line {lines[0][0]}: duplicate column(s) {', '.join(dup)}")
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(
            f"{path}: missing column(s) {', '.join(missing)} (header has: {', '.join(header)})")
    data = lines[1:]
    if not data:
        raise InputError(f"{path}: no data rows after the header")
    values = {h: [] for h in header}
    for n, row in data:
        if len(row) != len(header):
            raise InputError(
                f"{path} line {n}: {len(row)} values, but the header has {len(header)} columns")
        for h, cell in zip(header, row):
            cell = cell.strip()
            if h in text_columns:
                values[h].append(cell)
            elif cell == "":
                values[h].append(math.nan)
            else:
                try:
                    values[h].append(float(cell))
                except ValueError:
                    raise InputError(f"{path} line {n}, column {h}: '{cell}' is not a number")
    numeric = {h: np.asarray(v, dtype=float) for h, v in values.items() if h not in text_columns}
    text = {h: v for h, v in values.items() if h in text_columns}
    return Table(path, header, numeric, text)


def require_values(table, name):
    if not table.has(name):
        raise InputError(f"{table.path}: column {name} has no values")
    return table.col(name)


def require_time(table, name="time_s"):
    """The time column: present, finite and strictly increasing."""
    t = table.col(name)
    if t is None:
        raise InputError(f"{table.path}: missing column {name}")
    bad = np.flatnonzero(~np.isfinite(t))
    if bad.size:
        raise InputError(f"{table.path}: {name} is empty or not finite in data row {bad[0] + 1}")
    if t.size > 1 and not np.all(np.diff(t) > 0):
        k = int(np.flatnonzero(np.diff(t) <= 0)[0])
        raise InputError(f"{table.path}: {name} must increase (data rows {k + 1} and {k + 2})")
    return t


def indexed_columns(table, prefix):
    """Columns prefix0..prefix{n-1} (e.g. cell_0.. or action_0..) ordered by index."""
    pat = re.compile(re.escape(prefix) + r"(\d+)$")
    found = {}
    for c in table.columns:
        m = pat.match(c)
        if m:
            found[int(m.group(1))] = c
    if found and sorted(found) != list(range(len(found))):
        raise InputError(
            f"{table.path}: columns {prefix}N must be numbered 0..{len(found) - 1} without gaps")
    return [found[i] for i in range(len(found))]
