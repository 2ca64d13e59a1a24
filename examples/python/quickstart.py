# %% [markdown]
# # bearing_fmu from Python: simulate, analyse, diagnose
#
# A notebook in the percent format (`# %%` cells: VS Code, Spyder and JupyterLab with jupytext
# run it cell by cell; `python examples/python/quickstart.py` runs it whole). Install the wheel
# first: `bash scripts/build-wheel.sh x86_64 && pip install target/wheels/bearing_fmu-*x86_64.whl`.

# %%
import numpy as np

import bearing_fmu as bf

FS = 51200  # Hz, the sensor's sample rate (simulate's default)

# %% [markdown]
# ## Simulate the chapter's largest outer-race spall (OR3)
#
# `set` takes the variable table's names (`bf.variables()`) and values in the table's unit, or
# text with a unit for the speed. The result unpacks as `t, outputs`.

# %%
t, y = bf.simulate(case="OR3", duration=1.0, set={"shaft.speed": "25Hz", "load.y": 200},
                   outputs=["sensor.ay", "inner.y"])
ay = y["sensor.ay"][2560:]  # from 0.05 s on: the start-up transient left out
print(f"{len(t)} samples, sensor.ay RMS {ay.std():.3f} m/s², peak {np.abs(ay).max():.1f} m/s²")

# %% [markdown]
# ## The bearing's fault frequencies, from the variable table's outputs

# %%
r = bf.simulate(case="OR3", duration=0.01, outputs=["freq.bpfo", "freq.bpfi", "freq.bsf"])
bpfo = r["freq.bpfo"][-1]
print({name: round(float(v[-1]), 2) for name, v in r.outputs.items()})

# %% [markdown]
# ## Envelope spectrum: the band from the kurtogram, BPFO and its harmonics in it
#
# `min_bandwidth`: a demodulation band must be wider than the modulation it is to show (BPFO's
# harmonics), or the kurtogram may pick a narrow low band.

# %%
k = bf.kurtogram(ay, FS, min_bandwidth=1000)
print(f"kurtogram's band {k.best_band_hz[0]:.0f}–{k.best_band_hz[1]:.0f} Hz, "
      f"spectral kurtosis {k.best_kurtosis:.1f}")
e = bf.envelope(ay, FS, band=k.best_band_hz, squared=True, prewhiten=True)
for n in (1, 2, 3):
    window = np.abs(e.frequency_hz - n * bpfo) < 0.02 * n * bpfo
    f_peak = e.frequency_hz[window][np.argmax(e.amplitude[window])]
    print(f"{n}×BPFO = {n * bpfo:7.2f} Hz: envelope peak at {f_peak:7.2f} Hz")

# %% [markdown]
# ## The automatic diagnosis: the dict `bearing diagnose --json` prints

# %%
d = bf.diagnose(ay, FS, bearing="1204", shaft_hz=25)
print("verdict:", d["verdict"])
for reason in d["reasons"]:
    print("  ", reason)

# %% [markdown]
# ## A table for pandas, and the FMU for any FMI host

# %%
try:
    df = bf.simulate(case="IR2", duration=0.1, outputs=None).to_pandas()
    print(df.describe().T[["mean", "std"]].head())
except ImportError:
    print("pandas is not installed: to_pandas() needs it")
print("FMI 2 FMU:", bf.fmu_path("RollingBearing", fmi_version=2))
# fmpy.simulate_fmu(str(bf.fmu_path()), stop_time=0.1) runs it, with the same bits as simulate

# %% [markdown]
# ## Errors are the CLI's

# %%
try:
    bf.simulate(set={"shaft.sped": 25})
except bf.BearingError as err:  # a ValueError
    print("BearingError:", err)
