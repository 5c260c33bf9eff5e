/* Test-only stand-in for Windows' bcryptprimitives.dll under Wine 8 (Debian
 * 12's), which lacks it. Rust's std on Windows takes its random bytes (the
 * seeds of HashMap's hasher) from ProcessPrng in that DLL, so a Rust DLL or
 * program does not load under Wine 8 without it. This one forwards to
 * RtlGenRandom (advapi32's SystemFunction036), which Wine has. Windows 10
 * and later have the real DLL: it is put into the Wine prefix only
 * (build/cross/setup.sh --run), never into an FMU. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) {
            return FALSE;
        }
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
