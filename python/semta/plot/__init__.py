"""The figures of semta run and campaign directories: the code behind `semta plot`.

    python3 -m semta.plot RUN_DIR [--only NAME ...] [--format png|svg|pdf ...]
    python3 -m semta.plot CAMPAIGN_DIR [--only NAME ...] [--format ...]

Modules, in the order they build on each other:
  readers      the run directory: CSV tables, metrics.json, scenario.toml, run.h5 (Run)
  style        sizes, colours, colour-map limits, peak-held images
  frame        the saved frame of run.h5 and the range-Doppler drawing the cube views share
  target       RCS over frequency and aspect, the trajectory and the units
  processing   receive signal, correlation spectrum, range and range-Doppler cubes
  single_unit  measurements, SNR, tracks and errors of each unit
  multistatic  the fused track, its ellipses, errors and NEES
  views        VIEWS: every view figure by name
  campaign     error against run time, errors against each sweep axis, detection against SNR
  output       atomic figure files
  cli          the two command lines; __main__ adds the signal handling

From a notebook:

    from semta.plot import readers, style, views
    style.apply_style()
    fig = views.VIEWS["viewRDCube"](readers.Run("out/semta_20261224T010000Z"))

Importing this package imports only the standard library; its modules import
numpy and matplotlib, and h5py when a figure reads run.h5.
"""

EXIT_MISSING_MODULES = 3  # exit status of the command line when numpy, h5py or matplotlib is missing


def missing_module_line(error):
    """The one line the command line prints for an ImportError of a dependency."""
    return (f"semta.plot: Python module {error.name or error} is not installed (scripts/setup.sh installs numpy, "
            "h5py and matplotlib)")
