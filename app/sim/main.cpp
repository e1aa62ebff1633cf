// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-sim: serves the simulated hand (two ST3025 servos, the fingers and their flex
// sensors) on a pseudo-terminal in real time. The first line on stdout is the pty's path;
// point dextra-cli, Dextra Studio or any Feetech tool at it. Runs until SIGINT/SIGTERM.
#include "dextra/bus/busmonitor.h"
#include "dextra/bus/realtime.h"
#include "dextra/sim/replay.h"
#include "dextra/sim/simhand.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

using namespace dextra;

namespace {

volatile std::sig_atomic_t g_stop = 0;

void onSignal(int)
{
    g_stop = 1;
}

struct Pty
{
    int master = -1;
    int slave = -1; ///< kept open so the master never sees a hang-up between clients
    QByteArray path;
};

bool openRawPty(Pty &pty)
{
    char name[256] = {};
    if (openpty(&pty.master, &pty.slave, name, nullptr, nullptr) != 0)
        return false;
    termios t{};
    tcgetattr(pty.slave, &t);
    cfmakeraw(&t);
    tcsetattr(pty.slave, TCSANOW, &t);
    fcntl(pty.master, F_SETFL, fcntl(pty.master, F_GETFL) | O_NONBLOCK);
    pty.path = name;
    return true;
}

bool makeLink(const QString &link, const QByteArray &target)
{
    const QByteArray l = QFile::encodeName(link);
    QFileInfo info(link);
    if (info.isSymLink())
        ::unlink(l.constData());
    else if (info.exists()) {
        std::fprintf(stderr, "dextra-sim: --link %s: exists and is not a symlink; not replaced\n", l.constData());
        return false;
    }
    if (::symlink(target.constData(), l.constData()) != 0) {
        std::fprintf(stderr, "dextra-sim: --link %s: %s\n", l.constData(), std::strerror(errno));
        return false;
    }
    return true;
}

/// Writes without ever blocking the simulation: bytes nobody reads (no client, or a flex
/// stream nobody listens to) are dropped once the pty buffer is full, as on a real wire.
void writeAll(int fd, const QByteArray &bytes)
{
    qsizetype done = 0;
    int retries = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.constData() + done, std::size_t(bytes.size() - done));
        if (n < 0) {
            if (errno == EINTR)
                continue;
            if (errno == EAGAIN && ++retries < 3) {
                pollfd p{fd, POLLOUT, 0};
                ::poll(&p, 1, 0);
                continue;
            }
            return;
        }
        done += n;
    }
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("dextra-sim"));
    QCoreApplication::setApplicationVersion(QStringLiteral(DEXTRA_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Serves the simulated Dextra hand (two ST3025 servos, IDs 1 and 2, 1 Mbaud STS protocol) "
        "on a pseudo-terminal. Prints the pty path as the first line of stdout."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption link(QStringLiteral("link"), QStringLiteral("Also create a symlink PATH to the pty."), QStringLiteral("PATH"));
    const QCommandLineOption flex(QStringLiteral("flex"), QStringLiteral("Stream the flex sensors as text lines 'micros,mv1,mv2' on a second pty (its path is the second stdout line)."));
    const QCommandLineOption flexLink(QStringLiteral("flex-link"), QStringLiteral("Symlink PATH to the flex-sensor pty (implies --flex)."), QStringLiteral("PATH"));
    const QCommandLineOption corrupt(QStringLiteral("corrupt"), QStringLiteral("Probability a byte is corrupted (0…1)."), QStringLiteral("RATE"), QStringLiteral("0"));
    const QCommandLineOption drop(QStringLiteral("drop"), QStringLiteral("Probability a byte is lost (0…1)."), QStringLiteral("RATE"), QStringLiteral("0"));
    const QCommandLineOption delay(QStringLiteral("delay"), QStringLiteral("Extra reply delay, ms."), QStringLiteral("MS"), QStringLiteral("0"));
    const QCommandLineOption echo(QStringLiteral("echo"), QStringLiteral("Echo every byte received, like some adapters."));
    const QCommandLineOption usbFrame(QStringLiteral("usb-frame"), QStringLiteral("Deliver replies on multiples of this many ms, like a full-speed USB-CDC adapter (1); default 0 = at once."), QStringLiteral("MS"), QStringLiteral("0"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed (noise, faults)."), QStringLiteral("N"), QStringLiteral("1"));
    // The servo firmware drops a partial request after 0.5 ms of silence (ServoParams::rxIdleReset,
    // kept by the in-process wire model). Over a pty a client's write() calls are separated by
    // the host's scheduling, often by many ms, so here the gap is a host's, not a wire's.
    const QCommandLineOption frameGap(QStringLiteral("frame-gap"), QStringLiteral("Drop a partial request after this many ms without bytes (0.1…10000; default 100: a client that writes a request in several parts on a busy host is still answered; the servo's own 0.5 ms suits only a real wire)."), QStringLiteral("MS"), QStringLiteral("100"));
    const QCommandLineOption normalScheduling(QStringLiteral("no-realtime"), QStringLiteral("Do not ask for real-time scheduling (SCHED_FIFO), which keeps replies on time on a busy machine."));
    const QCommandLineOption replay(QStringLiteral("replay"),
                                    QStringLiteral("Replay the requests of a bus capture (the bus monitor's file) into a fresh "
                                                   "simulated hand at their captured times and compare its replies with the "
                                                   "captured ones; prints the summary, exits 0 when every reply matched, 1 otherwise."),
                                    QStringLiteral("CAPTURE"));
    parser.addOptions({link, flex, flexLink, corrupt, drop, delay, echo, usbFrame, frameGap, seed, normalScheduling, replay});
    parser.process(app);
    if (parser.isSet(replay)) {
        auto r = replayCapture(parser.value(replay));
        if (!r) {
            std::fprintf(stderr, "dextra-sim: %s\n", qPrintable(r.errorString()));
            return 1;
        }
        std::printf("%d requests replayed, %d with the captured replies, %d differing\n", r->requests, r->matched,
                    r->requests - r->matched);
        for (const QString &m : r->mismatches)
            std::printf("%s\n", qPrintable(m));
        return r->matched == r->requests ? 0 : 1;
    }
    // Handlers before anything is announced, so a SIGTERM right after start is a clean exit.
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::signal(SIGPIPE, SIG_IGN);

    sim::HandConfig config = sim::HandConfig::builtHand();
    bool ok1 = false, ok2 = false, ok3 = false, ok4 = false;
    config.faults.corruptRate = parser.value(corrupt).toDouble(&ok1);
    config.faults.dropRate = parser.value(drop).toDouble(&ok2);
    config.faults.extraDelay = parser.value(delay).toDouble(&ok3) / 1000.0;
    config.seed = parser.value(seed).toUInt(&ok4);
    config.faults.echo = parser.isSet(echo);
    bool ok5 = false;
    config.faults.usbFrame = parser.value(usbFrame).toDouble(&ok5) / 1000.0;
    if (!ok5 || config.faults.usbFrame < 0 || config.faults.usbFrame > 0.1) {
        std::fprintf(stderr, "dextra-sim: --usb-frame takes 0…100 ms\n");
        return 2;
    }
    bool ok6 = false;
    const double gapMs = parser.value(frameGap).toDouble(&ok6);
    if (!ok6 || !(gapMs >= 0.1 && gapMs <= 10000)) {
        std::fprintf(stderr, "dextra-sim: --frame-gap takes 0.1…10000 ms, got '%s'\n", qPrintable(parser.value(frameGap)));
        return 2;
    }
    config.servo.rxIdleReset = gapMs / 1000.0;
    if (!ok1 || !ok2 || !ok3 || !ok4 || config.faults.corruptRate < 0 || config.faults.corruptRate > 1
        || config.faults.dropRate < 0 || config.faults.dropRate > 1 || config.faults.extraDelay < 0) {
        std::fprintf(stderr, "dextra-sim: --corrupt/--drop take 0…1, --delay ms ≥ 0, --seed an unsigned integer\n");
        return 2;
    }

    Pty bus;
    if (!openRawPty(bus)) {
        std::fprintf(stderr, "dextra-sim: openpty: %s\n", std::strerror(errno));
        return 1;
    }
    Pty flexPty;
    const bool withFlex = parser.isSet(flex) || parser.isSet(flexLink);
    if (withFlex && !openRawPty(flexPty)) {
        std::fprintf(stderr, "dextra-sim: openpty (flex): %s\n", std::strerror(errno));
        return 1;
    }
    // Links first, then the path: whoever reads the first line may use either at once.
    if (parser.isSet(link) && !makeLink(parser.value(link), bus.path))
        return 1;
    if (parser.isSet(flexLink) && !makeLink(parser.value(flexLink), flexPty.path))
        return 1;
    std::printf("%s\n", bus.path.constData());
    if (withFlex)
        std::printf("%s\n", flexPty.path.constData());
    std::fflush(stdout);

    // A servo answers within ~100 µs whatever the PC is doing; a simulator descheduled by a
    // compiler for a few ms would look like a lost reply. Without the permission it still
    // runs, only less punctually.
    if (!parser.isSet(normalScheduling)) {
        if (Status rt = RealtimeScheduling::request(); !rt)
            std::fprintf(stderr, "dextra-sim: %s; replies may be late on a busy machine\n", qPrintable(rt.errorString()));
    }
    sim::SimulatedHand hand(config);
    const auto start = std::chrono::steady_clock::now();
    const auto now = [start] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    char buffer[4096];
    while (!g_stop) {
        double wait = 0.002;
        if (const auto next = hand.nextOutputTime())
            wait = std::clamp(*next - now(), 0.0, wait);
        pollfd p{bus.master, POLLIN, 0};
        const timespec ts{0, long(wait * 1e9)};
        const int ready = ::ppoll(&p, 1, &ts, nullptr);
        const double t = now();
        if (ready > 0 && (p.revents & POLLIN)) {
            for (;;) {
                const ssize_t n = ::read(bus.master, buffer, sizeof buffer);
                if (n <= 0)
                    break;
                hand.advanceTo(t);
                hand.receive(QByteArray(buffer, int(n)), t);
            }
        }
        const QByteArray out = hand.takeOutput(now());
        if (!out.isEmpty())
            writeAll(bus.master, out);
        if (withFlex) {
            QByteArray lines;
            for (const FlexSample &s : hand.takeFlexSamples())
                lines += QByteArray::number(qint64(s.time * 1e6)) + ',' + QByteArray::number(s.mv[0], 'f', 1) + ','
                         + QByteArray::number(s.mv[1], 'f', 1) + '\n';
            if (!lines.isEmpty())
                writeAll(flexPty.master, lines);
        } else {
            hand.takeFlexSamples();
        }
    }
    if (parser.isSet(link))
        ::unlink(QFile::encodeName(parser.value(link)).constData());
    if (parser.isSet(flexLink))
        ::unlink(QFile::encodeName(parser.value(flexLink)).constData());
    return 0;
}
