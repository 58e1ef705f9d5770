/*
 * A stand-in for Windows' bcryptprimitives.dll, for running the Windows binaries under
 * Debian's wine 8 only (scripts/foreign-platforms.sh); it is never packaged.
 *
 * Rust's standard library on Windows draws its random numbers (the seeds of HashMap) from
 * ProcessPrng, which Windows 10 and 11 export from bcryptprimitives.dll. Wine 8 has no such
 * DLL, so the FMU's DLL and the masters fail to load there. This one forwards to
 * BCryptGenRandom, which wine has.
 */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length)
{
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!BCRYPT_SUCCESS(BCryptGenRandom(NULL, data, chunk, BCRYPT_USE_SYSTEM_PREFERRED_RNG))) {
            return FALSE;
        }
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
