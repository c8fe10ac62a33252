// Whether the window can open at all, asked before QApplication exists: with DISPLAY set but no
// X server behind it, Qt's xcb plugin prints several lines and aborts; the explorer wants its one
// line "stickslip-explorer: no display available; ..." and exit status 2 instead.
//
// The probe is cheap and never talks X: it only connects a socket and closes it again.
//   ":N", "unix:N", "unix/…:N"   the local server's socket: Linux's abstract "@/tmp/.X11-unix/XN",
//                                then the file /tmp/.X11-unix/XN (AF_UNIX, non-blocking)
//   "host:N", "tcp/host:N"       TCP to host, port 6000 + N
// each with a short timeout (default 1 s in all). Names it cannot read ("/path/org.xquartz:0",
// DECnet "host::N") are left to Qt.
#pragma once

#include <QString>

namespace stickslip::explorer {

enum class DisplayProbe {
    Answers,   // something accepted the connection
    NoAnswer,  // nothing listens there (or it did not answer in time)
    Unknown,   // a display name this probe does not interpret: let Qt try
};

// An X11 display name, parsed as libxcb does ("[protocol/][host]:display[.screen]").
struct X11Display {
    bool valid = false;
    QString protocol;  // "", "unix", "tcp", "inet", "inet6"
    QString host;      // empty or "unix" for the local socket
    int number = -1;
    bool local() const;  // reached through the AF_UNIX socket
};
X11Display parseX11Display(const QString& name);

DisplayProbe probeX11Display(const QString& name, int timeoutMs = 1000);

// Whether Qt would pick its xcb plugin: -platform NAME when given, else QT_QPA_PLATFORM, else
// (unset) xcb unless a Wayland compositor is announced by WAYLAND_DISPLAY.
bool platformWouldBeXcb(const QString& platformOption, const QString& qpaPlatformEnv,
                        bool waylandDisplaySet);

}  // namespace stickslip::explorer
