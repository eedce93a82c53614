"""Reading the experiments' result CSVs (experiments/README.md): the lines starting with '#'
describe the run (experiment, seed, options, revision) and are skipped; the rest is one header
line and the rows. Shared by every plot script in this folder."""
import csv


def read_rows(path):
    """Rows of a result CSV as dicts keyed by column name."""
    with open(path, newline="") as f:
        lines = [line for line in f if line.strip() and not line.startswith("#")]
    return list(csv.DictReader(lines))

