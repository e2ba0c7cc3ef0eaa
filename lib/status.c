/* status.c - status strings and the runtime version. */
#include "zerotwo.h"

#define ZT_STR2(x) #x
#define ZT_STR(x) ZT_STR2(x)

unsigned zt_version(void)
{
    return (unsigned)ZT_VERSION_NUMBER;
}

const char *zt_version_string(void)
{
    return ZT_STR(ZT_VERSION_MAJOR) "." ZT_STR(ZT_VERSION_MINOR) "." ZT_STR(
        ZT_VERSION_PATCH);
}

const char *zt_status_string(zt_status status)
{
    switch (status) {
    case ZT_OK:
        return "success";
    case ZT_ERR_INVALID_ARGUMENT:
        return "invalid argument";
    case ZT_ERR_OUT_OF_MEMORY:
        return "out of memory";
    case ZT_ERR_TOO_LARGE:
        return "count beyond the documented limits";
    case ZT_ERR_BAD_STATE:
        return "call out of order";
    case ZT_ERR_ARRAY_MISMATCH:
        return "no array left, or an array of another size";
    case ZT_ERR_UNSUPPORTED:
        return "option combination not supported by this mode";
    default:
        return "unknown status";
    }
}
