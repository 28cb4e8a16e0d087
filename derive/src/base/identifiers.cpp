// Reserved names: keywords, standard macros and the generated code's own words.
#include "base/identifiers.hpp"

#include <algorithm>
#include <cctype>
#include <set>

namespace derive {
namespace {

const std::set<std::string>& keywords() {
    // C++20 keywords and alternative tokens, and the C11/C23 keywords C++ lacks.
    static const std::set<std::string> names = {
        "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
        "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
        "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete",
        "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
        "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
        "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
        "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
        "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
        "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
        "restrict", "typeof", "typeof_unqual"};
    return names;
}

const std::set<std::string>& macros() {
    // Every macro not starting with _ that g++/gcc 12 with glibc 2.36 define after including
    // the headers named in identifiers.hpp, in gnu and strict modes (`g++ -dM -E`), and i386;
    // M_* and FP_* are refused as prefixes. I (<complex.h>) is not among them: the generated
    // code never includes <complex.h>, and I is a moment of inertia in most models.
    static const std::set<std::string> names = {
        "BIG_ENDIAN", "BUFSIZ", "BYTE_ORDER", "E2BIG", "EACCES", "EADDRINUSE", "EADDRNOTAVAIL", "EADV",
        "EAFNOSUPPORT", "EAGAIN", "EALREADY", "EBADE", "EBADF", "EBADFD", "EBADMSG", "EBADR", "EBADRQC", "EBADSLT",
        "EBFONT", "EBUSY", "ECANCELED", "ECHILD", "ECHRNG", "ECOMM", "ECONNABORTED", "ECONNREFUSED", "ECONNRESET",
        "EDEADLK", "EDEADLOCK", "EDESTADDRREQ", "EDOM", "EDOTDOT", "EDQUOT", "EEXIST", "EFAULT", "EFBIG", "EHOSTDOWN",
        "EHOSTUNREACH", "EHWPOISON", "EIDRM", "EILSEQ", "EINPROGRESS", "EINTR", "EINVAL", "EIO", "EISCONN", "EISDIR",
        "EISNAM", "EKEYEXPIRED", "EKEYREJECTED", "EKEYREVOKED", "EL2HLT", "EL2NSYNC", "EL3HLT", "EL3RST", "ELIBACC",
        "ELIBBAD", "ELIBEXEC", "ELIBMAX", "ELIBSCN", "ELNRNG", "ELOOP", "EMEDIUMTYPE", "EMFILE", "EMLINK", "EMSGSIZE",
        "EMULTIHOP", "ENAMETOOLONG", "ENAVAIL", "ENETDOWN", "ENETRESET", "ENETUNREACH", "ENFILE", "ENOANO", "ENOBUFS",
        "ENOCSI", "ENODATA", "ENODEV", "ENOENT", "ENOEXEC", "ENOKEY", "ENOLCK", "ENOLINK", "ENOMEDIUM", "ENOMEM",
        "ENOMSG", "ENONET", "ENOPKG", "ENOPROTOOPT", "ENOSPC", "ENOSR", "ENOSTR", "ENOSYS", "ENOTBLK", "ENOTCONN",
        "ENOTDIR", "ENOTEMPTY", "ENOTNAM", "ENOTRECOVERABLE", "ENOTSOCK", "ENOTSUP", "ENOTTY", "ENOTUNIQ", "ENXIO",
        "EOF", "EOPNOTSUPP", "EOVERFLOW", "EOWNERDEAD", "EPERM", "EPFNOSUPPORT", "EPIPE", "EPROTO", "EPROTONOSUPPORT",
        "EPROTOTYPE", "ERANGE", "EREMCHG", "EREMOTE", "EREMOTEIO", "ERESTART", "ERFKILL", "EROFS", "ESHUTDOWN",
        "ESOCKTNOSUPPORT", "ESPIPE", "ESRCH", "ESRMNT", "ESTALE", "ESTRPIPE", "ETIME", "ETIMEDOUT", "ETOOMANYREFS",
        "ETXTBSY", "EUCLEAN", "EUNATCH", "EUSERS", "EWOULDBLOCK", "EXDEV", "EXFULL", "EXIT_FAILURE", "EXIT_SUCCESS",
        "FD_CLR", "FD_ISSET", "FD_SET", "FD_SETSIZE", "FD_ZERO", "FILENAME_MAX", "FOPEN_MAX", "HUGE_VAL", "HUGE_VALF",
        "HUGE_VALL", "HUGE_VAL_F128", "HUGE_VAL_F32", "HUGE_VAL_F32X", "HUGE_VAL_F64", "HUGE_VAL_F64X", "INFINITY",
        "LITTLE_ENDIAN", "L_ctermid", "L_cuserid", "L_tmpnam", "MATH_ERREXCEPT", "MATH_ERRNO", "MAXFLOAT",
        "MB_CUR_MAX", "NAN", "NFDBITS", "NULL", "PDP_ENDIAN", "P_tmpdir", "RAND_MAX", "RENAME_EXCHANGE",
        "RENAME_NOREPLACE", "RENAME_WHITEOUT", "SEEK_CUR", "SEEK_DATA", "SEEK_END", "SEEK_HOLE", "SEEK_SET", "SNAN",
        "SNANF", "SNANF128", "SNANF32", "SNANF32X", "SNANF64", "SNANF64X", "SNANL", "TMP_MAX", "WCONTINUED",
        "WEXITED", "WEXITSTATUS", "WIFCONTINUED", "WIFEXITED", "WIFSIGNALED", "WIFSTOPPED", "WNOHANG", "WNOWAIT",
        "WSTOPPED", "WSTOPSIG", "WTERMSIG", "WUNTRACED", "alloca", "assert", "assert_perror", "be16toh", "be32toh",
        "be64toh", "errno", "fpclassify", "htobe16", "htobe32", "htobe64", "htole16", "htole32", "htole64", "i386",
        "isfinite", "isgreater", "isgreaterequal", "isinf", "isless", "islessequal", "islessgreater", "isnan",
        "isnormal", "issubnormal", "isunordered", "le16toh", "le32toh", "le64toh", "linux", "math_errhandling",
        "offsetof", "signbit", "static_assert", "stderr", "stdin", "stdout", "unix", "va_arg", "va_copy", "va_end",
        "va_start",
    };
    return names;
}

const std::set<std::string>& own_words() {
    static const std::set<std::string> names = {"sin", "cos", "tan", "sqrt", "exp", "log", "abs", "Pi",
                                                "T", "Params", "std", "pow"};
    return names;
}

}  // namespace

std::string reserved_because(const std::string& name) {
    if (keywords().count(name)) return "it is a C or C++ keyword";
    if (macros().count(name) || name.rfind("M_", 0) == 0 || name.rfind("FP_", 0) == 0)
        return "it is a macro of the C and C++ standard headers, which would rewrite the generated code";
    if (name.find("__") != std::string::npos) return "C and C++ reserve names containing \"__\" to the compiler";
    if (own_words().count(name)) return "the expression syntax or the generated code uses it";
    return "";
}

bool is_identifier(const std::string& s) {
    if (s.empty() || s.size() > 64) return false;
    if (!(std::isalpha(static_cast<unsigned char>(s[0])))) return false;
    return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

bool is_cpp_identifier(const std::string& name) { return is_identifier(name) && reserved_because(name).empty(); }

}  // namespace derive
