"""The view figures by name (the original system's RadarScenario view*
methods): each takes a readers.Run and returns a matplotlib Figure, or raises
readers.LeftOut saying why the run cannot have it."""
from .multistatic import view_errors_multi, view_tracking_multi
from .processing import (view_correlation_fft, view_incoherent_cube, view_range_cube, view_range_time_domain,
                         view_rd_cube, view_rx_signal)
from .single_unit import view_detections, view_errors_single, view_snr, view_tracking_single
from .target import view_rcs_ang, view_rcs_freq, view_traj


VIEWS = {
    "viewRCSFreq": view_rcs_freq,
    "viewRCSAng": view_rcs_ang,
    "viewTraj": view_traj,
    "viewRxSignal": view_rx_signal,
    "viewCorrelationFFT": view_correlation_fft,
    "viewRangeTimeDomain": view_range_time_domain,
    "viewRangeCube": view_range_cube,
    "viewRDCube": view_rd_cube,
    "viewIncoherentCube": view_incoherent_cube,
    "viewDetections": view_detections,
    "viewSNR": view_snr,
    "viewTrackingSingle": view_tracking_single,
    "viewTrackingMulti": view_tracking_multi,
    "viewErrorsSingle": view_errors_single,
    "viewErrorsMulti": view_errors_multi,
}
DEFAULT_VIEWS = list(VIEWS)  # drawn without --only
