"""Several targets in one figure: a colour and a name per target. The first
target keeps the truth colour (black) and a one-target figure its old
legend, so the figures of one-target runs stay as they were; each other
target is drawn over them in its own colour, its name in the legend."""
from matplotlib.lines import Line2D

from .style import TRUTH_COLOR

TARGET_COLORS = (TRUTH_COLOR, "#8c564b", "#17becf", "#bcbd22", "#9467bd", "#7f7f7f")


def target_color(index):
    return TARGET_COLORS[index % len(TARGET_COLORS)]


def other_targets(run):
    """(index, name, colour, truth rows) of every target after the first (none in a one-target run)."""
    names = run.target_names()
    return [(i, name, target_color(i), run.truth_of(name)) for i, name in enumerate(names) if i > 0]


def first_target_label(run, label):
    """The first target's legend label: `label` alone with one target, with the target's name with several."""
    names = run.target_names()
    return label if len(names) == 1 else f"{label}: {names[0]}"


def target_handles(run, lw=1.4):
    """Legend entries of the targets after the first."""
    return [Line2D([], [], color=c, lw=lw, label=f"truth: {name}") for _, name, c, _ in other_targets(run)]
