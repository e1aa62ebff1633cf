// SPDX-License-Identifier: GPL-3.0-or-later
#include "control/busmonitorpanel.h"

#include "dextra/bus/busmonitor.h"
#include "dextra/bus/handconnection.h"
#include "dextra/bus/stsprotocol.h"

#include <QCheckBox>
#include <QColor>
#include <QComboBox>
#include <QCoreApplication>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>
#include <utility>

namespace dextra {

namespace {

const QString kBuilderSource = QStringLiteral("packet builder");
const QString kOnKey = QStringLiteral("control/monitorOn");

constexpr sts::Instruction kInstructions[] = {sts::Instruction::Ping,     sts::Instruction::Read,
                                              sts::Instruction::Write,    sts::Instruction::RegWrite,
                                              sts::Instruction::Action,   sts::Instruction::SyncRead,
                                              sts::Instruction::SyncWrite};

} // namespace

BusFrameModel::BusFrameModel(int maxRows, QObject *parent)
    : QAbstractTableModel(parent)
    , m_maxRows(maxRows)
{
}

void BusFrameModel::append(std::vector<BusFrame> frames)
{
    if (frames.size() > std::size_t(m_maxRows)) // only the ones that stay
        frames.erase(frames.begin(), frames.end() - m_maxRows);
    if (frames.empty())
        return;
    const int first = int(m_frames.size());
    beginInsertRows({}, first, first + int(frames.size()) - 1);
    for (BusFrame &f : frames)
        m_frames.push_back(std::move(f));
    endInsertRows();
    if (const int extra = int(m_frames.size()) - m_maxRows; extra > 0) {
        beginRemoveRows({}, 0, extra - 1);
        m_frames.erase(m_frames.begin(), m_frames.begin() + extra);
        endRemoveRows();
    }
}

int BusFrameModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_frames.size());
}

int BusFrameModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant BusFrameModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= int(m_frames.size()))
        return {};
    const BusFrame &f = m_frames[std::size_t(index.row())];
    const bool request = f.direction == BusFrame::Direction::Request;
    if (role == Qt::ForegroundRole)
        return f.verdict != BusFrame::Verdict::Ok || (!request && f.code > 0) ? QVariant(QColor(0xc6, 0x28, 0x28)) : QVariant();
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case Time: return QString::number(std::llround(f.time * 1e6));
    case Direction: return request ? QStringLiteral("→") : QStringLiteral("←");
    case Id: return f.id >= 0 ? QString::number(f.id) : QStringLiteral("–");
    case Instruction: return request ? instructionName(f.code) : BusMonitorPanel::tr("reply");
    case Decoded: return f.decoded;
    case Bytes: return QString::fromLatin1(f.raw.toHex(' ').toUpper());
    case Checksum: return f.verdict == BusFrame::Verdict::Ok ? BusMonitorPanel::tr("ok") : BusMonitorPanel::tr("rejected: %1").arg(f.reason);
    case RoundTrip: return f.roundTrip >= 0 ? QString::number(std::llround(f.roundTrip * 1e6)) : QString();
    case Source: return f.source;
    default: return {};
    }
}

QVariant BusFrameModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    const QString titles[ColumnCount] = {BusMonitorPanel::tr("time (µs)"), BusMonitorPanel::tr("dir"), BusMonitorPanel::tr("ID"),
                                         BusMonitorPanel::tr("instruction"), BusMonitorPanel::tr("decoded"), BusMonitorPanel::tr("bytes"),
                                         BusMonitorPanel::tr("checksum"), BusMonitorPanel::tr("round trip (µs)"), BusMonitorPanel::tr("sent by")};
    return section >= 0 && section < ColumnCount ? QVariant(titles[section]) : QVariant();
}

BusMonitorPanel::BusMonitorPanel(HandConnection *hand, QWidget *parent)
    : QWidget(parent)
    , m_hand(hand)
    , m_timer(new QTimer(this))
{
    setObjectName(QStringLiteral("busMonitor"));
    m_on = new QCheckBox(tr("Monitor the bus"));
    m_on->setObjectName(QStringLiteral("monitorOn"));
    m_on->setToolTip(tr("Show every frame on the hand's connection (off: nothing is recorded)"));
    connect(m_on, &QCheckBox::toggled, this, &BusMonitorPanel::setMonitoring);
    m_pause = new QCheckBox(tr("Pause"));
    m_pause->setObjectName(QStringLiteral("pause"));
    m_filterId = new QSpinBox;
    m_filterId->setObjectName(QStringLiteral("filterId"));
    m_filterId->setRange(-1, sts::kBroadcastId);
    m_filterId->setSpecialValueText(tr("every ID"));
    m_filterId->setValue(-1);
    m_filterInstruction = new QComboBox;
    m_filterInstruction->setObjectName(QStringLiteral("filterInstruction"));
    m_filterInstruction->addItem(tr("every instruction"), -1);
    for (sts::Instruction i : kInstructions)
        m_filterInstruction->addItem(instructionName(int(i)), int(i));
    m_errorsOnly = new QCheckBox(tr("errors only"));
    m_errorsOnly->setObjectName(QStringLiteral("errorsOnly"));
    m_errorsOnly->setToolTip(tr("Rejected bytes and replies with a status bit set"));
    m_capture = new QPushButton(tr("Capture…"));
    m_capture->setObjectName(QStringLiteral("capture"));
    m_capture->setEnabled(false);
    connect(m_capture, &QPushButton::clicked, this, &BusMonitorPanel::toggleCapture);
    m_counts = new QLabel;
    m_counts->setObjectName(QStringLiteral("monitorCounts"));
    auto *top = new QHBoxLayout;
    top->addWidget(m_on);
    top->addWidget(m_pause);
    top->addWidget(new QLabel(tr("ID")));
    top->addWidget(m_filterId);
    top->addWidget(m_filterInstruction);
    top->addWidget(m_errorsOnly);
    top->addWidget(m_capture);
    top->addStretch();
    top->addWidget(m_counts);

    m_frames = new BusFrameModel(kMaxRows, this);
    m_table = new QTableView;
    m_table->setObjectName(QStringLiteral("frames"));
    m_table->setModel(m_frames);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    // Rows of one height: the view need not measure thousands of rows.
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 4);
    // The decoded values are what a user reads: they take the width the others leave. Widths
    // from the font, not from the rows (measuring thousands of rows would cost every refresh).
    QHeaderView *header = m_table->horizontalHeader();
    const int digit = m_table->fontMetrics().horizontalAdvance(QLatin1Char('0'));
    const std::pair<int, int> widths[] = {{BusFrameModel::Time, 11}, {BusFrameModel::Direction, 4},
                                          {BusFrameModel::Id, 5}, {BusFrameModel::Instruction, 12},
                                          {BusFrameModel::Bytes, 30}, {BusFrameModel::Checksum, 9},
                                          {BusFrameModel::RoundTrip, 13}, {BusFrameModel::Source, 14}};
    for (const auto &[column, digits] : widths)
        header->resizeSection(column, digits * digit + 16);
    header->setSectionResizeMode(BusFrameModel::Decoded, QHeaderView::Stretch);
    m_table->setMinimumHeight(160);

    m_builderInstruction = new QComboBox;
    m_builderInstruction->setObjectName(QStringLiteral("builderInstruction"));
    for (sts::Instruction i : {sts::Instruction::Ping, sts::Instruction::Read, sts::Instruction::Write,
                               sts::Instruction::RegWrite, sts::Instruction::Action})
        m_builderInstruction->addItem(instructionName(int(i)), int(i));
    m_builderId = new QSpinBox;
    m_builderId->setObjectName(QStringLiteral("builderId"));
    m_builderId->setRange(0, sts::kBroadcastId);
    m_builderId->setValue(1);
    m_builderAddress = new QSpinBox;
    m_builderAddress->setObjectName(QStringLiteral("builderAddress"));
    m_builderAddress->setRange(0, 255);
    m_builderData = new QLineEdit;
    m_builderData->setObjectName(QStringLiteral("builderData"));
    m_builderData->setPlaceholderText(tr("hex bytes, e.g. FC 08 (READ: the length)"));
    auto *send = new QPushButton(tr("Send"));
    send->setObjectName(QStringLiteral("builderSend"));
    send->setToolTip(tr("One request through the bus's own path: the soft limits apply"));
    connect(send, &QPushButton::clicked, this, &BusMonitorPanel::sendPacket);
    auto *builder = new QHBoxLayout;
    builder->addWidget(new QLabel(tr("Packet")));
    builder->addWidget(m_builderInstruction);
    builder->addWidget(new QLabel(tr("ID")));
    builder->addWidget(m_builderId);
    builder->addWidget(new QLabel(tr("address")));
    builder->addWidget(m_builderAddress);
    builder->addWidget(m_builderData, 1);
    builder->addWidget(send);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(m_table, 1);
    layout->addLayout(builder);

    m_timer->setInterval(100);
    connect(m_timer, &QTimer::timeout, this, &BusMonitorPanel::refresh);
    // A user who debugs the bus across restarts finds the monitor as they left it.
    m_on->setChecked(QSettings().value(kOnKey, false).toBool());
    connect(m_on, &QCheckBox::toggled, this, [](bool on) { QSettings().setValue(kOnKey, on); });
}

BusMonitorPanel::~BusMonitorPanel()
{
    if (m_monitor && m_hand)
        m_hand->stopMonitor();
}

void BusMonitorPanel::setMonitoring(bool on)
{
    if (!m_hand)
        return;
    if (on) {
        m_monitor = m_hand->startMonitor();
        m_last = 0;
        m_timer->start();
    } else {
        m_timer->stop();
        m_hand->stopMonitor();
        if (m_monitor)
            m_monitor->stopCapture();
        m_monitor.reset();
        m_capturing = false;
        m_capture->setText(tr("Capture…"));
    }
    m_capture->setEnabled(on);
}

bool BusMonitorPanel::shown(const BusFrame &f)
{
    m_filter.id = m_filterId->value();
    m_filter.instruction = m_filterInstruction->currentData().toInt();
    m_filter.errorsOnly = m_errorsOnly->isChecked();
    return m_filter.accepts(f);
}

void BusMonitorPanel::refresh()
{
    // Hidden (another tab or workspace in front) or paused, the panel does nothing: the
    // monitor's ring keeps the frames and the panel catches up when it is shown again. Its
    // table was the GUI thread's largest cost while Play threw at 1 kHz of logging, and that
    // time came off the simulated hand's and the bus thread's share of the cores.
    if (!m_monitor || m_pause->isChecked() || !isVisible())
        return;
    const std::vector<BusFrame> frames = m_monitor->framesAfter(m_last);
    if (frames.empty())
        return;
    m_last = frames.back().sequence;
    std::vector<BusFrame> rows;
    for (const BusFrame &f : frames)
        if (shown(f)) // every frame, in order: the filter follows requests to their replies
            rows.push_back(f);
    m_frames->append(std::move(rows));
    m_table->scrollToBottom();
    m_counts->setText(tr("%1 frames seen, %2 dropped from the ring").arg(m_monitor->seen()).arg(m_monitor->dropped()));
}

void BusMonitorPanel::toggleCapture()
{
    if (!m_monitor)
        return;
    if (m_capturing) {
        m_monitor->stopCapture();
        m_capturing = false;
        m_capture->setText(tr("Capture…"));
        Q_EMIT message(tr("Capture stopped."));
        return;
    }
    const QString path = m_capturePath ? m_capturePath()
                                       : QFileDialog::getSaveFileName(this, tr("Capture the bus to"), QString(),
                                                                      tr("Bus captures (*.capture)"));
    if (path.isEmpty())
        return;
    if (Status s = m_monitor->startCapture(path); !s)
        return Q_EMIT message(s.errorString());
    m_capturing = true;
    m_capture->setText(tr("Stop capture"));
    Q_EMIT message(tr("Capturing every frame to %1.").arg(path));
}

void BusMonitorPanel::sendPacket()
{
    const auto instruction = sts::Instruction(m_builderInstruction->currentData().toInt());
    const int id = m_builderId->value();
    const int address = m_builderAddress->value();
    const QString typed = m_builderData->text().simplified().remove(QLatin1Char(' '));
    const QByteArray bytes = QByteArray::fromHex(typed.toLatin1());
    if (typed.size() % 2 != 0 || QString::fromLatin1(bytes.toHex()).compare(typed, Qt::CaseInsensitive) != 0)
        return Q_EMIT message(tr("Packet data: '%1' is not hex bytes").arg(m_builderData->text()));
    if ((instruction == sts::Instruction::Write || instruction == sts::Instruction::RegWrite) && bytes.isEmpty())
        return Q_EMIT message(tr("Packet data: a write needs at least one byte"));
    if (instruction == sts::Instruction::Read && bytes.size() != 1)
        return Q_EMIT message(tr("Packet data: READ takes one byte, the length (1–%1)").arg(sts::kMaxLengthByte - 2));
    if (!m_hand)
        return;
    QPointer<BusMonitorPanel> self(this);
    m_hand->submit(BusPriority::Wizard, [self, instruction, id, address, bytes](BusSession &w) {
        const Status s = w.transact([&](BusController &bus) -> Status {
            switch (instruction) {
            case sts::Instruction::Ping: return bus.ping(id);
            case sts::Instruction::Read: {
                auto r = bus.read(id, address, std::uint8_t(bytes[0]));
                return r ? Status(Ok{}) : Status(r.error());
            }
            case sts::Instruction::Write: return bus.write(id, address, bytes, id != sts::kBroadcastId);
            case sts::Instruction::RegWrite: return bus.regWrite(id, address, bytes);
            case sts::Instruction::Action: return bus.action();
            default: return Error{QStringLiteral("unsupported")};
            }
        });
        const QString text = s ? tr("%1 to servo %2 sent.").arg(instructionName(int(instruction))).arg(id) : s.errorString();
        QMetaObject::invokeMethod(QCoreApplication::instance(), [self, text] {
            if (self)
                Q_EMIT self->message(text);
        }, Qt::QueuedConnection);
    }, kBuilderSource);
}

} // namespace dextra
