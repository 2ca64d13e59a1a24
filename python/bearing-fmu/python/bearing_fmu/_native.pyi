"""Type stubs of the compiled extension ``bearing_fmu._native`` (src/lib.rs).

The public API is ``bearing_fmu`` (``__init__.py``, typed inline); these functions take the
``bearing`` CLI's options as they are, after ``__init__.py`` has converted the arguments.
"""

from typing import Dict, List, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

FAULT_BAND_REL_TOL: float

class BearingError(ValueError):
    """A bad argument, input file or run: the message is the ``bearing`` CLI's one line."""

def version() -> str: ...
def simulate(
    *,
    case: str,
    preset: str,
    bearing: Optional[str],
    set: List[str],
    duration: float,
    sample_rate: float,
    input: Optional[str],
    speed_profile: str,
    per_ball: bool,
    outputs: Optional[List[str]],
    rig: Optional[str],
) -> Tuple[npt.NDArray[np.float64], Dict[str, np.ndarray]]: ...
def variables_table(model: Optional[str] = None) -> List[Dict[str, str]]: ...
def spectrum(
    x: npt.NDArray[np.float64],
    fs: float,
    *,
    window: str,
    segment: Optional[int],
    overlap: float,
    nfft: Optional[int],
    detrend: bool,
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def envelope(
    x: npt.NDArray[np.float64],
    fs: float,
    *,
    band: Union[None, str, Tuple[float, float]],
    squared: bool,
    prewhiten: bool,
    filter: str,
    max_level: int,
    min_bandwidth: float,
    nfft: Optional[int],
) -> Tuple[
    npt.NDArray[np.float64],
    npt.NDArray[np.float64],
    Tuple[float, float],
    npt.NDArray[np.float64],
    float,
]: ...
def kurtogram(
    x: npt.NDArray[np.float64], fs: float, *, max_level: int, min_bandwidth: float
) -> Tuple[Tuple[float, float, float, float], npt.NDArray[np.float64]]: ...
def cwt(
    x: npt.NDArray[np.float64],
    fs: float,
    *,
    wavelet: str,
    scales: Optional[str],
    log_scales: Optional[str],
    frequencies: Optional[str],
    precision: int,
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def diagnose_json(
    x: npt.NDArray[np.float64],
    fs: float,
    *,
    bearing: Optional[str],
    balls: Optional[int],
    ball_diameter: Optional[float],
    pitch_diameter: Optional[float],
    contact_angle: Optional[float],
    shaft_hz: Optional[float],
    band: Union[None, str, Tuple[float, float]],
    slip_tolerance: float,
    no_prewhiten: bool,
    no_squared: bool,
) -> str: ...
def sweep(
    plan: str, out: str, *, jobs: Optional[int], runs: Optional[str], no_table: bool, quiet: bool
) -> None: ...
