/* Test-only stand-in for Windows 10's bcryptprimitives.dll, for running the Windows host under
 * wine 8 (Debian 12), whose bcryptprimitives lacks ProcessPrng. Rust's standard library imports
 * ProcessPrng (its HashMap keys and random seeds), so without it the FMU's DLL does not load under
 * wine, although it does on every Windows 10 and later. tests/suite/platforms.rs builds this next to
 * the host executable only; it is never packaged into an FMU.
 *
 * ProcessPrng fills the buffer from the system's random generator and always succeeds, as
 * documented; here RtlGenRandom (advapi32's SystemFunction036) provides the bytes. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
