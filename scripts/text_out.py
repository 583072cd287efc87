"""Where a report script's text goes: the file given by -o, or standard output without one."""

import sys


def write_text(text, path=None):
    if path:
        with open(path, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
