#include "display_check.h"

#include <QStringList>

#if defined(__unix__)
#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>
#endif

namespace stickslip::explorer {

bool X11Display::local() const {
    return valid && (protocol == QLatin1String("unix") ||
                     (protocol.isEmpty() && (host.isEmpty() || host == QLatin1String("unix"))));
}

X11Display parseX11Display(const QString& name) {
    X11Display d;
    QString rest = name.trimmed();
    if (rest.isEmpty() || rest.startsWith(QLatin1Char('/'))) return d;  // a socket path (XQuartz)
    const int slash = rest.indexOf(QLatin1Char('/'));
    const int colon = rest.lastIndexOf(QLatin1Char(':'));
    if (colon < 0) return d;
    if (slash >= 0 && slash < colon) {
        d.protocol = rest.left(slash).toLower();
        rest = rest.mid(slash + 1);
    }
    if (!d.protocol.isEmpty() && d.protocol != QLatin1String("unix") &&
        d.protocol != QLatin1String("tcp") && d.protocol != QLatin1String("inet") &&
        d.protocol != QLatin1String("inet6"))
        return d;
    const int c = rest.lastIndexOf(QLatin1Char(':'));
    QString host = rest.left(c);
    if (host.endsWith(QLatin1Char(':'))) return d;  // DECnet "host::N"
    if (host.startsWith(QLatin1Char('[')) && host.endsWith(QLatin1Char(']')))
        host = host.mid(1, host.size() - 2);  // "[::1]:0"
    QString number = rest.mid(c + 1);
    if (const int dot = number.indexOf(QLatin1Char('.')); dot >= 0) number.truncate(dot);
    bool ok = false;
    const int n = number.toInt(&ok);
    if (!ok || n < 0 || n > 59535 || number.isEmpty() || !number.at(0).isDigit()) return d;
    d.host = host;
    d.number = n;
    d.valid = true;
    return d;
}

bool platformWouldBeXcb(const QString& platformOption, const QString& qpaPlatformEnv,
                        bool waylandDisplaySet) {
    QString spec = platformOption.isEmpty() ? qpaPlatformEnv : platformOption;
    spec = spec.section(QLatin1Char(';'), 0, 0).section(QLatin1Char(':'), 0, 0).trimmed();
    if (spec.isEmpty()) return !waylandDisplaySet;
    return spec == QLatin1String("xcb");
}

#if defined(__unix__)

namespace {

using Clock = std::chrono::steady_clock;

int remainingMs(Clock::time_point deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    return left.count() > 0 ? int(left.count()) : 0;
}

// Connects a non-blocking socket; true when the connection is established before the deadline.
bool connectWithin(int family, const sockaddr* address, socklen_t length, Clock::time_point deadline) {
    const int fd = ::socket(family, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (fd < 0) return false;
    bool connected = false;
    int r;
    do {
        r = ::connect(fd, address, length);
    } while (r < 0 && errno == EINTR);
    if (r == 0) {
        connected = true;
    } else if (errno == EINPROGRESS || errno == EAGAIN) {
        pollfd p{fd, POLLOUT, 0};
        for (;;) {
            const int ready = ::poll(&p, 1, remainingMs(deadline));
            if (ready < 0 && errno == EINTR) continue;
            if (ready > 0) {
                int error = 0;
                socklen_t size = sizeof error;
                connected = ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &size) == 0 && error == 0;
            }
            break;
        }
    }
    ::close(fd);
    return connected;
}

bool connectUnix(const std::string& path, bool abstract, Clock::time_point deadline) {
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    const std::size_t offset = abstract ? 1 : 0;
    if (path.size() + offset >= sizeof address.sun_path) return false;
    std::memcpy(address.sun_path + offset, path.data(), path.size());
    const socklen_t length =
        socklen_t(offsetof(sockaddr_un, sun_path) + offset + path.size() + (abstract ? 0 : 1));
    return connectWithin(AF_UNIX, reinterpret_cast<const sockaddr*>(&address), length, deadline);
}

bool connectTcp(const QString& host, int port, Clock::time_point deadline) {
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* list = nullptr;
    const QByteArray h = host.toUtf8();
    const QByteArray service = QByteArray::number(port);
    if (::getaddrinfo(h.constData(), service.constData(), &hints, &list) != 0 || !list) return false;
    bool connected = false;
    for (addrinfo* a = list; a && !connected && remainingMs(deadline) > 0; a = a->ai_next)
        connected = connectWithin(a->ai_family, a->ai_addr, a->ai_addrlen, deadline);
    ::freeaddrinfo(list);
    return connected;
}

}  // namespace

DisplayProbe probeX11Display(const QString& name, int timeoutMs) {
    const X11Display d = parseX11Display(name);
    if (!d.valid) return DisplayProbe::Unknown;
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeoutMs < 1 ? 1 : timeoutMs);
    if (d.local()) {
        const std::string path = "/tmp/.X11-unix/X" + std::to_string(d.number);
#if defined(__linux__)
        if (connectUnix(path, true, deadline)) return DisplayProbe::Answers;
#endif
        return connectUnix(path, false, deadline) ? DisplayProbe::Answers : DisplayProbe::NoAnswer;
    }
    return connectTcp(d.host, 6000 + d.number, deadline) ? DisplayProbe::Answers
                                                          : DisplayProbe::NoAnswer;
}

#else

DisplayProbe probeX11Display(const QString&, int) { return DisplayProbe::Unknown; }

#endif

}  // namespace stickslip::explorer
