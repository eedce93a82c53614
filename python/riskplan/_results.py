"""Readers of the CLI's result files: experiment CSVs (experiments/README.md) and flight logs
(flightlog/flight_log.h). Columns become numpy arrays (float64 when every value is a number, else str);
the provenance in the files' headers becomes `metadata`. With as_frame=True they are pandas
DataFrames, the metadata in DataFrame.attrs."""
import csv
import io

import numpy as np


class Table(dict):
    """Column name -> numpy array, in file order, with the file's header as `metadata`."""

    def __init__(self, columns, metadata, source):
        super().__init__(columns)
        self.metadata = metadata
        self.source = source

    def __repr__(self):
        n = len(next(iter(self.values()))) if self else 0
        return f"Table({self.source!r}: {n} rows, columns {list(self)})"

    def to_frame(self):
        pd = _pandas()
        frame = pd.DataFrame(dict(self))
        frame.attrs.update(self.metadata)
        frame.attrs["source"] = self.source
        return frame


def _pandas():
    try:
        import pandas
    except ImportError as e:  # pragma: no cover - depends on the machine
        raise ImportError("as_frame=True needs pandas (Debian package python3-pandas)") from e
    return pandas


def _column(values):
    try:
        return np.array([float(v) for v in values], dtype=np.float64)
    except ValueError:
        return np.array(values, dtype=str)


def _columns(header, rows, source):
    for n, row in enumerate(rows, start=1):
        if len(row) != len(header):
            raise ValueError(f"{source}: row {n} has {len(row)} fields, the header {len(header)}")
    return {name: _column([row[i] for row in rows]) for i, name in enumerate(header)}


def read_experiment_csv(path, as_frame=False):
    """An experiment's table (DIR/<table>.csv): metadata from its '# key value' lines (version,
    git_revision, seed, runs, quick, shard, parameter.<name>, timing_columns, ...)."""
    metadata, lines = {}, []
    with open(path, newline="") as f:
        for line in f:
            if line.startswith("#"):
                key, _, value = line[1:].strip().partition(" ")
                metadata[key] = value
            elif line.strip():
                lines.append(line)
    rows = list(csv.reader(io.StringIO("".join(lines))))
    if not rows:
        raise ValueError(f"{path}: no header row")
    table = Table(_columns(rows[0], rows[1:], path), metadata, str(path))
    return table.to_frame() if as_frame else table


_UNESCAPE = {"\\\\": "\\", "\\t": "\t", "\\n": "\n"}


def _unescape(text):
    if "\\" not in text:
        return text
    out, i = [], 0
    while i < len(text):
        pair = text[i:i + 2]
        if pair in _UNESCAPE:
            out.append(_UNESCAPE[pair])
            i += 2
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


class FlightLog(dict):
    """Record type ("state", "cell", "plan", "goal", "goal_event", "crash", "end", ...) -> Table,
    with the log's header lines as `metadata` (format, git revision, world, seed, options)."""

    def __init__(self, tables, metadata, source, complete):
        super().__init__(tables)
        self.metadata = metadata
        self.source = source
        self.complete = complete  # the log ends with its `end` record

    def to_frames(self):
        return {name: table.to_frame() for name, table in self.items()}


def read_flight_log(path, as_frame=False):
    """A `riskplan fly` flight.log. A log cut short by a killed run reads up to its last complete
    line (then `complete` is False)."""
    metadata, columns, records = {}, {}, {}
    with open(path, newline="\n") as f:
        first = f.readline().rstrip("\n").split("\t")
        if first[0] != "riskplan-flight-log" or len(first) != 2:
            raise ValueError(f"{path}:1: not a riskplan flight log (expected "
                             f"'riskplan-flight-log<TAB>1')")
        metadata["format_version"] = first[1]
        for number, line in enumerate(f, start=2):
            if not line.endswith("\n"):
                break  # the unfinished last line of a killed run
            if line.startswith("#") or line == "\n":
                continue
            fields = [_unescape(x) for x in line[:-1].split("\t")]
            kind = fields[0]
            if kind == "header":
                metadata[fields[1]] = fields[2] if len(fields) > 2 else ""
            elif kind == "columns":
                columns[fields[1]] = fields[2:]
            elif kind in columns:
                names = columns[kind]
                if len(fields) - 1 < len(names):
                    raise ValueError(f"{path}:{number}: '{kind}' record has {len(fields) - 1} "
                                     f"fields, its columns {len(names)}")
                records.setdefault(kind, []).append(fields[1:len(names) + 1])
            else:
                raise ValueError(f"{path}:{number}: record type '{kind}' before its columns line")
    tables = {kind: Table(_columns(columns[kind], rows, f"{path} ({kind})"), metadata,
                          f"{path} ({kind})")
              for kind, rows in records.items()}
    log = FlightLog(tables, metadata, str(path), "end" in records)
    return log.to_frames() if as_frame else log
