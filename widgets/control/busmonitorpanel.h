// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/busmonitor.h"

#include <QAbstractTableModel>
#include <QPointer>
#include <QWidget>

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableView;
class QTimer;

namespace dextra {

class HandConnection;

/**
 * The frames a BusMonitorPanel shows, as a table model: the cells are formatted when the view
 * draws them (a few dozen rows), not for every frame that arrives (thousands a second).
 */
class BusFrameModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Time, Direction, Id, Instruction, Decoded, Bytes, Checksum, RoundTrip, Source, ColumnCount };
    explicit BusFrameModel(int maxRows, QObject *parent = nullptr);

    /// Adds frames at the end and drops the oldest beyond maxRows.
    void append(std::vector<BusFrame> frames);

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    int m_maxRows;
    std::deque<BusFrame> m_frames;
};

/**
 * The bus monitor: every frame on the hand's one connection as it happens (time in µs,
 * direction, ID, instruction, decoded registers and values, raw bytes, checksum verdict,
 * round trip, the part of the program that sent it), filtered by ID, instruction and errors,
 * with pause, the last kMaxRows rows shown (the monitor keeps a ring of its own) and an
 * optional capture to a file. The packet builder sends one request through the bus's own
 * path, so the soft limits refuse what they refuse everywhere. GUI thread only.
 */
class BusMonitorPanel : public QWidget
{
    Q_OBJECT

public:
    static constexpr int kMaxRows = 2000;

    explicit BusMonitorPanel(HandConnection *hand, QWidget *parent = nullptr);
    ~BusMonitorPanel() override;

    /// Where "Capture…" writes (default: a file dialog); empty = cancelled. For tests.
    void setCapturePathProvider(std::function<QString()> provider) { m_capturePath = std::move(provider); }
    BusMonitor *monitor() const { return m_monitor.get(); }

Q_SIGNALS:
    void message(const QString &text);

private:
    void setMonitoring(bool on);
    void refresh();
    bool shown(const BusFrame &frame);
    void toggleCapture();
    void sendPacket();

    QPointer<HandConnection> m_hand; ///< a workspace's own connection may go first
    std::shared_ptr<BusMonitor> m_monitor;
    std::uint64_t m_last = 0;
    QCheckBox *m_on;
    QCheckBox *m_pause;
    QSpinBox *m_filterId;
    QComboBox *m_filterInstruction;
    QCheckBox *m_errorsOnly;
    QPushButton *m_capture;
    QLabel *m_counts;
    BusFrameModel *m_frames;
    QTableView *m_table;
    QComboBox *m_builderInstruction;
    QSpinBox *m_builderId;
    QSpinBox *m_builderAddress;
    QLineEdit *m_builderData;
    QTimer *m_timer;
    bool m_capturing = false;
    FrameFilter m_filter;
    std::function<QString()> m_capturePath;
};

} // namespace dextra
