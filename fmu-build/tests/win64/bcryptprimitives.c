/* bcryptprimitives.dll for Wine 8, which lacks it: Rust's standard library imports ProcessPrng
 * from it (Windows 10 and later ship it). Forwards to RtlGenRandom (advapi32's
 * SystemFunction036). Built with MinGW next to the FMU's DLL by the win64 test only; the FMU
 * does not ship it. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG n = length > 0x7fffffffUL ? 0x7fffffffUL : (ULONG)length;
        if (!SystemFunction036(data, n)) return FALSE;
        data += n;
        length -= n;
    }
    return TRUE;
}
