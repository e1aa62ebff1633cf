// SPDX-License-Identifier: GPL-3.0-or-later
// Transports that wrap another (the simulated hand, usually on its virtual clock) to watch
// or disturb what passes: for the bus controller and logger tests.
#pragma once

#include "dextra/bus/transport.h"

#include <vector>

/// Forwards everything; subclasses override what they watch or disturb.
class WrappedTransport : public dextra::Transport
{
public:
    explicit WrappedTransport(dextra::Transport &inner) : m_inner(inner) {}
    dextra::Status open() override { return m_inner.open(); }
    void close() override { m_inner.close(); }
    bool isOpen() const override { return m_inner.isOpen(); }
    dextra::Status write(const QByteArray &b) override { return m_inner.write(b); }
    dextra::Result<QByteArray> read(double t) override { return m_inner.read(t); }
    double now() const override { return m_inner.now(); }
    void waitUntil(double t) override { m_inner.waitUntil(t); }
    dextra::Status setBaud(int baud) override { return m_inner.setBaud(baud); }
    int baud() const override { return m_inner.baud(); }
    QString description() const override { return m_inner.description(); }

protected:
    dextra::Transport &m_inner;
};

/// Keeps every byte the controller wrote: "never reaches the bus".
class RecordingTransport : public WrappedTransport
{
public:
    using WrappedTransport::WrappedTransport;
    dextra::Status write(const QByteArray &b) override
    {
        written.append(b);
        packets.push_back(b);
        return m_inner.write(b);
    }

    QByteArray written;
    std::vector<QByteArray> packets;
};

/**
 * The process is descheduled for `stall` seconds, as a loaded desktop or a VM pause does,
 * and the other end with it: during the chosen read the clock jumps past the wait and the
 * reply, held up, only comes with the next read; during the chosen waitUntil the clock
 * jumps before the wait. Counting starts at 1; 0 = never.
 */
class StallingTransport : public WrappedTransport
{
public:
    using WrappedTransport::WrappedTransport;
    dextra::Result<QByteArray> read(double t) override
    {
        if (!m_held.isEmpty())
            return std::exchange(m_held, QByteArray());
        auto bytes = m_inner.read(t);
        if (++reads == stallAtRead && bytes) {
            m_held = *bytes;
            m_inner.waitUntil(m_inner.now() + stall);
            return QByteArray();
        }
        return bytes;
    }
    void waitUntil(double t) override
    {
        if (++waits == stallAtWait)
            m_inner.waitUntil(m_inner.now() + stall);
        m_inner.waitUntil(t);
    }

    double stall = 0.05;
    int stallAtRead = 0;
    int stallAtWait = 0;
    int reads = 0;
    int waits = 0;

private:
    QByteArray m_held;
};
