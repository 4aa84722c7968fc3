"""The command lines: `python3 -m semta.plot RUN_DIR` draws the view figures of a
run directory, `python3 -m semta.plot CAMPAIGN_DIR` the figures of a campaign
directory (`semta plot` runs this, from its embedded copy of the package).

    python3 -m semta.plot RUN_DIR [--only NAME ...] [--format png|svg|pdf ...]

One figure per view, written to RUN_DIR/figures/<Name>.<fmt> for every format
(default: the scene's [simulation] save_format). A figure the run cannot have
(no run.h5, no cubes, a binary frame, no tracks.csv, ...) is left out with one
line on stdout saying why. Exit 0 when everything that could be drawn was
written, 1 when drawing a figure failed, 2 when RUN_DIR is not a run directory,
one of its files is truncated or corrupt (named in one line), or an argument is
unknown, 3 when numpy, h5py or matplotlib is missing, 130 on SIGINT/SIGTERM
(__main__ removes the figure being written; no traceback). docs/figures.md
describes each figure and the reason lines.
"""
import argparse
import json
import sys
import tomllib
from pathlib import Path

import matplotlib.pyplot as plt

from . import EXIT_MISSING_MODULES, missing_module_line
from .bench import bench_views, read_report
from .campaign import campaign_views
from .output import save_atomic
from .readers import CorruptFile, LeftOut, Run, UsageError
from .style import FORMATS, apply_style
from .views import DEFAULT_VIEWS, VIEWS

PROG = "semta.plot"


class OneLineParser(argparse.ArgumentParser):
    def error(self, message):
        raise UsageError(message)


def parse_args(argv):
    p = OneLineParser(prog=PROG, description="Figures of a semta run directory (the view* figures).")
    p.add_argument("run_dir", metavar="RUN_DIR", help="a run directory written by `semta run`")
    p.add_argument("--only", action="append", default=[], metavar="NAME",
                   help="draw only this figure (repeatable): " + ", ".join(VIEWS))
    p.add_argument("--format", action="append", default=[], metavar="FMT", dest="formats",
                   help="output format (repeatable): png, svg, pdf; default: the scene's save_format")
    a = p.parse_args(argv)
    for name in a.only:
        if name not in VIEWS:
            raise UsageError(f"unknown figure '{name}' for --only (valid: {', '.join(VIEWS)})")
    for fmt in a.formats:
        if fmt not in FORMATS:
            raise UsageError(f"unknown format '{fmt}' for --format (valid: {', '.join(FORMATS)})")
    return a


def main(argv):
    if argv and not argv[0].startswith("-") and (Path(argv[0]) / "bench.json").is_file() \
            and not (Path(argv[0]) / "scenario.toml").is_file():
        return bench_main(argv)  # a report directory (semta bench)
    if argv and not argv[0].startswith("-") and (Path(argv[0]) / "summary.json").is_file() \
            and not (Path(argv[0]) / "scenario.toml").is_file():
        return campaign_main(argv)  # a campaign directory (semta campaign)
    try:
        args = parse_args(argv)
        run_dir = Path(args.run_dir)
        if not run_dir.is_dir():
            raise UsageError(f"{run_dir}: not a directory (expected a run directory written by `semta run`)")
        if not (run_dir / "scenario.toml").is_file():
            raise UsageError(f"{run_dir}: no scenario.toml (not a run directory written by `semta run`)")
        try:
            run = Run(run_dir)
        except (tomllib.TOMLDecodeError, OSError) as e:
            raise UsageError(f"{run_dir / 'scenario.toml'}: cannot be read: {e}") from None
        formats = args.formats or list(run.get("simulation", "save_format", default=None) or ["png"])
        for fmt in formats:
            if fmt not in FORMATS:
                raise UsageError(f"{run_dir / 'scenario.toml'}: [simulation] save_format: unknown format '{fmt}' "
                                 f"(valid: {', '.join(FORMATS)})")
    except UsageError as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2
    formats = list(dict.fromkeys(formats))
    names = list(dict.fromkeys(args.only)) if args.only else DEFAULT_VIEWS
    # Every file is checked before the first figure, so a truncated one stops
    # the script naming it, instead of some figures claiming it is absent.
    try:
        run.check_files()
    except CorruptFile as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        run.close()
        return 2
    except ImportError as e:
        print(missing_module_line(e), file=sys.stderr)
        return EXIT_MISSING_MODULES
    apply_style()
    figdir = run_dir / "figures"
    status = 0
    try:
        for name in names:
            try:
                fig = VIEWS[name](run)
            except LeftOut as e:
                print(f"{name}: left out: {e}", flush=True)
                plt.close("all")
                continue
            except CorruptFile as e:
                print(f"{PROG}: {e}", file=sys.stderr, flush=True)
                return 2
            except ImportError as e:
                print(missing_module_line(e), file=sys.stderr, flush=True)
                return EXIT_MISSING_MODULES
            except Exception as e:  # a bug in a figure: report it, draw the others, exit 1
                print(f"{name}: failed: {type(e).__name__}: {e}", file=sys.stderr, flush=True)
                plt.close("all")
                status = 1
                continue
            try:
                figdir.mkdir(exist_ok=True)
                written = [save_atomic(fig, figdir, name, fmt) for fmt in formats]
            except OSError as e:
                print(f"{name}: failed to write: {e}", file=sys.stderr, flush=True)
                status = 1
                continue
            finally:
                plt.close(fig)
            print(f"{name}: wrote " + ", ".join(str(p.relative_to(run_dir)) for p in written), flush=True)
    finally:
        run.close()
    return status


def campaign_main(argv):
    p = OneLineParser(prog=PROG, description="Figures of a semta campaign directory.")
    p.add_argument("campaign_dir")
    p.add_argument("--only", action="append", default=[])
    p.add_argument("--format", action="append", default=[], dest="formats")
    try:
        a = p.parse_args(argv)
        for fmt in a.formats:
            if fmt not in FORMATS:
                raise UsageError(f"unknown format '{fmt}' for --format (valid: {', '.join(FORMATS)})")
        cdir = Path(a.campaign_dir)
        with open(cdir / "summary.json") as f:
            summary = json.load(f)
    except (UsageError, OSError, json.JSONDecodeError) as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2
    apply_style()
    views = {name: make for name, make in campaign_views(summary).items() if not a.only or name in a.only}
    return draw_views(views, cdir, a.formats or ["png"])


def draw_views(views, base_dir, formats):
    """Each view (a name and a function of no argument returning a Figure) into
    base_dir/figures, one line per view; exit status 1 when any failed."""
    figdir = base_dir / "figures"
    figdir.mkdir(exist_ok=True)
    status = 0
    for name, make in views.items():
        try:
            fig = make()
        except LeftOut as e:
            print(f"{name}: left out: {e}", flush=True)
            continue
        except Exception as e:
            print(f"{name}: failed: {type(e).__name__}: {e}", file=sys.stderr, flush=True)
            status = 1
            continue
        written = [save_atomic(fig, figdir, name, fmt) for fmt in formats]
        plt.close(fig)
        print(f"{name}: wrote " + ", ".join(str(w.relative_to(base_dir)) for w in written), flush=True)
    return status


def bench_main(argv):
    """A `semta bench` report directory: its roofline, beside the --compare reports."""
    p = OneLineParser(prog=PROG, description="The roofline of a semta bench report directory.")
    p.add_argument("report_dir")
    p.add_argument("--compare", action="append", default=[], metavar="REPORT",
                   help="another report (bench.json or its directory), drawn beside this one (repeatable)")
    p.add_argument("--format", action="append", default=[], dest="formats")
    try:
        a = p.parse_args(argv)
        for fmt in a.formats:
            if fmt not in FORMATS:
                raise UsageError(f"unknown format '{fmt}' for --format (valid: {', '.join(FORMATS)})")
        rdir = Path(a.report_dir)
        reports = [read_report(rdir)] + [read_report(c) for c in a.compare]
    except UsageError as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2
    apply_style()
    return draw_views(bench_views(reports), rdir, a.formats or ["png"])
