"""The acquisition's anti-alias filter through the FMUs (docs/model.md "The acquisition's
anti-alias filter"): fmpy runs each model with and without `sensor.antialias_hz`, and the
filtered `sensor.ay` is SciPy's Butterworth on the unfiltered one, an independent design and
implementation (scipy.signal.butter's zpk → sos against the model's closed-form sections)."""

import numpy as np
import pytest
import scipy.signal as ss
from fmpy import simulate_fmu

FS = 51_200.0
H = 1.0 / FS
N = 2048


def sensor(fmu, params):
    r = simulate_fmu(str(fmu), start_time=0.0, stop_time=N * H, output_interval=H, start_values=params,
                     output=["sensor.ax", "sensor.ay"])
    return r["sensor.ax"], r["sensor.ay"]


@pytest.mark.parametrize("model", ["RollingBearing", "BearingElement", "fmi3/RollingBearing"])
@pytest.mark.parametrize("order,corner", [(4, 20_000.0), (5, 0.42 * FS), (8, 3_000.0)])
def test_the_filtered_sensor_is_scipys_butterworth_sos_on_the_unfiltered_one(built, model, order, corner):
    # An outer-race spall and sensor noise: every sample is new, so a filter that lost a
    # sample, its state or a section would differ by the signal's own size. The model's start
    # is the first sample held forever, scipy's sosfilt_zi · x[0]. Both cascades compute the
    # same rational function in IEEE doubles; what differs is rounding, ~1e-16 per operation,
    # amplified by the poles' closeness to the unit circle (at 3 kHz, |z| ≈ 0.9) to well below
    # 1e-12 of the signal's RMS.
    base = {"fault.location": 1, "sensor.noise_rms": 0.5, "sensor.noise_seed": 3}
    bare = sensor(built[model], base)
    filtered = sensor(built[model], {**base, "sensor.antialias_hz": corner, "sensor.antialias_order": order})
    sos = ss.butter(order, corner, fs=FS, output="sos")
    for x, y in zip(bare, filtered):
        ref, _ = ss.sosfilt(sos, x, zi=ss.sosfilt_zi(sos) * x[0])
        assert np.max(np.abs(y - ref)) <= 1e-12 * np.sqrt(np.mean(x ** 2)), (model, order, corner)
        # and the filter is no identity: near the corner it takes power out
        assert np.std(y) < np.std(x)


def test_without_a_corner_the_fmu_gives_the_bits_of_no_filter(built):
    # sensor.antialias_hz = 0 (the default) with another order set: the same bits as the
    # default parameters (no state used)
    base = {"fault.location": 1, "sensor.noise_rms": 0.5}
    a = sensor(built["RollingBearing"], base)
    b = sensor(built["RollingBearing"], {**base, "sensor.antialias_hz": 0.0, "sensor.antialias_order": 7})
    for x, y in zip(a, b):
        assert x.tobytes() == y.tobytes()


@pytest.mark.parametrize("model", ["RollingBearing", "fmi3/RollingBearing", "BearingElement"])
def test_a_corner_at_half_the_sample_rate_is_an_fmu_error_with_the_reason(built, model):
    # the step returns fmi2Error / fmi3Error (fmpy raises) and the logger says why
    from fmpy.fmi1 import FMICallException  # fmpy raises it for every FMI version
    messages = []

    def logger(*args):  # FMI 2: (env, instance, status, category, message); FMI 3: (env, status, category, message)
        m = args[-1]
        messages.append(m.decode() if isinstance(m, bytes) else str(m))

    with pytest.raises(FMICallException):
        simulate_fmu(str(built[model]), start_time=0.0, stop_time=4 * H, output_interval=H,
                     start_values={"sensor.antialias_hz": FS / 2}, logger=logger)
    assert any("sensor.antialias_hz" in m and "f_s/2" in m for m in messages), messages
