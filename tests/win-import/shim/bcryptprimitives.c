/* TEST-ONLY shim, never shipped in an FMU. Rust's std for Windows imports ProcessPrng from
   bcryptprimitives.dll (Windows 10 and later); Wine 8 lacks that DLL, so the Wine test puts this
   stand-in beside the importer. It fills the buffer from RtlGenRandom (advapi32). */
#include <windows.h>
#include <ntsecapi.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    return RtlGenRandom(data, (ULONG)len);
}
