"""A host that unloads the FMU and then forks must not crash. On Linux the library registers
pthread_atfork handlers (src/fmu/registry.rs); the packaged binaries are linked by zig against
glibc 2.17, where dlclose did not remove them, so the next fork() (a subprocess with a
preexec_fn, after fmpy had freed an FMU) jumped into unmapped memory and killed the host with
SIGSEGV. build.rs links the library with -z nodelete. The host runs in a child process, so a
crash is this test's failure, not pytest's."""

import subprocess
import sys
import zipfile

HOST = r'''
import ctypes, os, sys, _ctypes, xml.etree.ElementTree as ET
so, md = sys.argv[1], sys.argv[2]
guid = ET.parse(md).getroot().get("guid").encode()
class Callbacks(ctypes.Structure):
    _fields_ = [(n, ctypes.c_void_p) for n in ("logger", "alloc", "free", "step", "env")]
libc = ctypes.CDLL(None)
cb = Callbacks(None, ctypes.cast(libc.calloc, ctypes.c_void_p), ctypes.cast(libc.free, ctypes.c_void_p), None, None)
lib = ctypes.CDLL(so)
lib.fmi2Instantiate.restype = ctypes.c_void_p
lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
c = lib.fmi2Instantiate(b"unload", 1, guid, None, ctypes.byref(cb), 0, 0)
assert c, "fmi2Instantiate failed"
lib.fmi2FreeInstance(c)
handle = lib._handle
del lib
_ctypes.dlclose(handle)
pid = os.fork()
if pid == 0:
    os._exit(0)
_, status = os.waitpid(pid, 0)
print("fork after unload: child status", status)
'''


def test_a_host_that_unloads_the_fmu_and_forks_does_not_crash(built, tmp_path):
    with zipfile.ZipFile(built["RollingBearing"]) as z:
        z.extractall(tmp_path)
    so = tmp_path / "binaries" / "linux64" / "RollingBearing.so"
    r = subprocess.run([sys.executable, "-c", HOST, str(so), str(tmp_path / "modelDescription.xml")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, f"the host died (returncode {r.returncode}): {r.stderr[-2000:]}"
    assert "child status 0" in r.stdout
