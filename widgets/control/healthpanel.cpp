// SPDX-License-Identifier: GPL-3.0-or-later
#include "control/healthpanel.h"

#include "common/plotwidget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace dextra {

namespace {

const std::array<QColor, 2> kServoColours{QColor(0x15, 0x65, 0xc0), QColor(0xe6, 0x51, 0x00)};
constexpr int kMaxServos = 2;

QString kindText(AlarmKind kind)
{
    switch (kind) {
    case AlarmKind::Temperature: return HealthPanel::tr("temperature");
    case AlarmKind::Voltage: return HealthPanel::tr("voltage");
    case AlarmKind::Stall: return HealthPanel::tr("stall");
    case AlarmKind::StatusBits: return HealthPanel::tr("status bits");
    case AlarmKind::Silent: return HealthPanel::tr("no reply");
    case AlarmKind::Protection: return HealthPanel::tr("protection acted");
    }
    return {};
}

QDoubleSpinBox *spin(const char *name, double lo, double hi, double step, int decimals, const QString &suffix)
{
    auto *s = new QDoubleSpinBox;
    s->setObjectName(QLatin1String(name));
    s->setRange(lo, hi);
    s->setSingleStep(step);
    s->setDecimals(decimals);
    s->setSuffix(suffix);
    s->setKeyboardTracking(false); // one change per typed value, not per key
    return s;
}

} // namespace

QString alarmLine(const Alarm &a)
{
    if (a.acknowledged)
        return HealthPanel::tr("%1 (acknowledged)").arg(a.text);
    if (!a.active)
        return HealthPanel::tr("%1 (over, not acknowledged)").arg(a.text);
    return a.text;
}

HealthPanel::HealthPanel(QWidget *parent)
    : QWidget(parent)
    , m_timer(new QTimer(this))
{
    setObjectName(QStringLiteral("healthPanel"));
    const std::array<std::pair<QString, QString>, 4> titles{{{tr("Temperature"), tr("°C")},
                                                             {tr("Supply voltage"), tr("V")},
                                                             {tr("Load"), tr("% of stall")},
                                                             {tr("Current"), tr("A")}}};
    auto *plots = new QGridLayout;
    for (std::size_t q = 0; q < m_plots.size(); ++q) {
        auto *p = new PlotWidget;
        p->setObjectName(QStringLiteral("healthPlot%1").arg(q));
        p->setTitle(titles[q].first);
        p->setAxisTitles(tr("min (0 = now)"), titles[q].second);
        for (int i = 0; i < kMaxServos; ++i)
            p->addSeries(tr("servo"), kServoColours[std::size_t(i)], PlotWidget::Style::Solid);
        p->setMessage(tr("No samples yet: connect to the hand."));
        p->setMinimumHeight(140);
        p->setItemPixmaps(false); // see there: Qt failed to paint into them in these charts
        m_plots[q] = p;
        plots->addWidget(p, int(q / 2), int(q % 2));
    }
    PlotWidget *t = m_plots[std::size_t(HealthQuantity::Temperature)];
    m_temperatureLimitSeries = t->addSeries(tr("alarm"), QColor(0xe6, 0x51, 0x00), PlotWidget::Style::Threshold);
    m_protectionLimitSeries = t->addSeries(tr("protection"), QColor(0xc6, 0x28, 0x28), PlotWidget::Style::Threshold);

    m_alarmList = new QTreeWidget;
    m_alarmList->setObjectName(QStringLiteral("alarmList"));
    m_alarmList->setHeaderLabels({tr("Servo"), tr("Alarm"), tr("State"), tr("What")});
    m_alarmList->setRootIsDecorated(false);
    m_alarmList->setSelectionMode(QAbstractItemView::SingleSelection);
    m_alarmList->header()->setStretchLastSection(true);
    m_alarmList->setMinimumHeight(90);
    m_acknowledge = new QPushButton(tr("Acknowledge"));
    m_acknowledge->setObjectName(QStringLiteral("acknowledge"));
    m_acknowledgeAll = new QPushButton(tr("Acknowledge all"));
    m_acknowledgeAll->setObjectName(QStringLiteral("acknowledgeAll"));
    connect(m_acknowledge, &QPushButton::clicked, this, [this] {
        const QTreeWidgetItem *item = m_alarmList->currentItem();
        if (!item)
            return;
        Q_EMIT acknowledgeRequested(item->data(0, Qt::UserRole).toInt(), AlarmKind(item->data(1, Qt::UserRole).toInt()));
    });
    connect(m_acknowledgeAll, &QPushButton::clicked, this, &HealthPanel::acknowledgeAllRequested);
    connect(m_alarmList, &QTreeWidget::currentItemChanged, this, &HealthPanel::refreshButtons);
    m_summary = new QLabel(tr("No alarms."));
    m_summary->setObjectName(QStringLiteral("alarmSummary"));
    m_summary->setWordWrap(true);

    const HealthThresholds h;
    const ProtectionOptions p;
    m_enabled = new QCheckBox(tr("Protection on"));
    m_enabled->setObjectName(QStringLiteral("protection"));
    m_enabled->setChecked(p.enabled);
    m_enabled->setToolTip(tr("After a sustained stall or over the temperature limit, drop the servo to the holding "
                             "torque or switch its torque off, and say why. Also holds a finger pushing on the palm."));
    m_action = new QComboBox;
    m_action->setObjectName(QStringLiteral("protectionAction"));
    m_action->addItem(tr("hold at the holding torque"), int(ProtectionAction::HoldingTorque));
    m_action->addItem(tr("switch torque off"), int(ProtectionAction::TorqueOff));
    m_stallTime = spin("stallTime", 0.1, 60, 0.1, 1, tr(" s"));
    m_stallTime->setValue(p.stallTime);
    m_maxTemperature = spin("maxTemperature", 20, 100, 1, 0, tr(" °C"));
    m_maxTemperature->setValue(p.maxTemperature);
    m_holdingTorque = spin("holdingTorque", 0, 100, 5, 0, tr(" %"));
    m_holdingTorque->setValue(p.holdingTorque / 10.0);
    m_alarmTemperature = spin("alarmTemperature", 20, 100, 1, 0, tr(" °C"));
    m_alarmTemperature->setValue(h.temperature);
    m_minVoltage = spin("minVoltage", 0, 25, 0.1, 1, tr(" V"));
    m_minVoltage->setValue(h.minVoltage);
    m_maxVoltage = spin("maxVoltage", 0, 25, 0.1, 1, tr(" V"));
    m_maxVoltage->setValue(h.maxVoltage);
    auto *settings = new QGroupBox(tr("Protection and alarms"));
    auto *form = new QFormLayout(settings);
    form->addRow(m_enabled);
    form->addRow(tr("Action"), m_action);
    form->addRow(tr("Stall longer than"), m_stallTime);
    form->addRow(tr("Temperature limit"), m_maxTemperature);
    form->addRow(tr("Holding torque"), m_holdingTorque);
    form->addRow(tr("Alarm from"), m_alarmTemperature);
    form->addRow(tr("Voltage alarm below"), m_minVoltage);
    form->addRow(tr("Voltage alarm above"), m_maxVoltage);
    connect(m_enabled, &QCheckBox::toggled, this, &HealthPanel::emitGuard);
    connect(m_action, &QComboBox::currentIndexChanged, this, &HealthPanel::emitGuard);
    for (QDoubleSpinBox *s : {m_stallTime, m_maxTemperature, m_holdingTorque, m_alarmTemperature, m_minVoltage, m_maxVoltage})
        connect(s, &QDoubleSpinBox::valueChanged, this, &HealthPanel::emitGuard);

    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_acknowledge);
    buttons->addWidget(m_acknowledgeAll);
    buttons->addStretch(1);
    auto *alarms = new QVBoxLayout;
    alarms->addWidget(m_summary);
    alarms->addWidget(m_alarmList, 1);
    alarms->addLayout(buttons);
    auto *bottom = new QHBoxLayout;
    bottom->addLayout(alarms, 2);
    bottom->addWidget(settings, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(plots, 3);
    layout->addLayout(bottom, 2);
    refreshButtons();

    m_timer->setInterval(500);
    connect(m_timer, &QTimer::timeout, this, [this] {
        if (isVisible()) // four charts laid out again cost the GUI thread: only when shown
            refreshPlots();
    });
    m_timer->start();
}

HealthThresholds HealthPanel::thresholds() const
{
    HealthThresholds h;
    h.temperature = m_alarmTemperature->value();
    h.minVoltage = m_minVoltage->value();
    h.maxVoltage = m_maxVoltage->value();
    return h;
}

ProtectionOptions HealthPanel::protection() const
{
    ProtectionOptions p;
    p.enabled = m_enabled->isChecked();
    p.action = ProtectionAction(m_action->currentData().toInt());
    p.stallTime = m_stallTime->value();
    p.maxTemperature = m_maxTemperature->value();
    p.holdingTorque = int(std::lround(m_holdingTorque->value() * 10));
    return p;
}

void HealthPanel::emitGuard()
{
    const HealthThresholds h = thresholds();
    const ProtectionOptions p = protection();
    for (QWidget *w : {static_cast<QWidget *>(m_action), static_cast<QWidget *>(m_stallTime),
                       static_cast<QWidget *>(m_maxTemperature), static_cast<QWidget *>(m_holdingTorque)})
        w->setEnabled(p.enabled);
    m_holdingTorque->setEnabled(p.enabled && p.action == ProtectionAction::HoldingTorque);
    if (Status s = h.validate(); !s) {
        m_summary->setText(tr("Not applied: %1").arg(s.errorString()));
        return;
    }
    Q_EMIT guardChanged(h, p);
    refreshPlots();
}

void HealthPanel::addRow(const LogRow &row, double time)
{
    m_now = time;
    m_trends.add(row, time);
    for (const ServoSample &s : row.servos)
        if (s.ok && !m_seriesOfId.count(s.id) && int(m_seriesOfId.size()) < kMaxServos) {
            const int series = int(m_seriesOfId.size());
            m_seriesOfId[s.id] = series;
            for (PlotWidget *p : m_plots)
                p->setSeriesName(series, tr("ID %1").arg(s.id));
        }
}

void HealthPanel::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    refreshPlots();
}

void HealthPanel::refreshPlots()
{
    for (std::size_t q = 0; q < m_plots.size(); ++q) {
        PlotWidget *p = m_plots[q];
        bool any = false;
        for (const auto &[id, series] : m_seriesOfId) {
            QList<QPointF> points;
            if (const HealthTrend *trend = m_trends.trend(id, HealthQuantity(q))) {
                for (const HealthTrend::Point &pt : trend->points())
                    points.append(QPointF((pt.time + trend->bucketWidth() / 2 - m_now) / 60.0, pt.mean));
            }
            any = any || !points.isEmpty();
            p->setSeriesData(series, points);
        }
        if (q == std::size_t(HealthQuantity::Temperature)) {
            const double span = -m_trends.span() / 60.0;
            p->setSeriesData(m_temperatureLimitSeries, {{span, m_alarmTemperature->value()}, {0, m_alarmTemperature->value()}});
            p->setSeriesData(m_protectionLimitSeries, {{span, m_maxTemperature->value()}, {0, m_maxTemperature->value()}});
            p->setSeriesVisible(m_protectionLimitSeries, m_enabled->isChecked());
        }
        p->setMessage(any ? QString() : tr("No samples yet: connect to the hand."));
        if (any) {
            p->fitRanges();
            // Every trend over the same window the trends keep, ending now: the four read
            // side by side, and a servo that went quiet shows as a line that stops short.
            p->setXRange(-m_trends.span() / 60.0, 0);
        }
    }
}

void HealthPanel::showAlarms(const QList<Alarm> &alarms)
{
    m_alarms = alarms;
    const QTreeWidgetItem *current = m_alarmList->currentItem();
    const int currentId = current ? current->data(0, Qt::UserRole).toInt() : -1;
    const int currentKind = current ? current->data(1, Qt::UserRole).toInt() : -1;
    m_alarmList->clear();
    int unacknowledged = 0;
    for (const Alarm &a : alarms) {
        auto *item = new QTreeWidgetItem(m_alarmList);
        item->setText(0, QString::number(a.id));
        item->setData(0, Qt::UserRole, a.id);
        item->setText(1, kindText(a.kind));
        item->setData(1, Qt::UserRole, int(a.kind));
        item->setText(2, a.acknowledged ? tr("acknowledged") : a.active ? tr("active") : tr("over"));
        item->setText(3, a.text);
        item->setToolTip(3, a.text);
        const QColor colour = a.acknowledged ? QColor(0xe6, 0x51, 0x00) : QColor(0xc6, 0x28, 0x28);
        for (int c = 0; c < 4; ++c)
            item->setForeground(c, colour);
        unacknowledged += a.acknowledged ? 0 : 1;
        if (a.id == currentId && int(a.kind) == currentKind)
            m_alarmList->setCurrentItem(item);
    }
    if (!m_alarmList->currentItem() && m_alarmList->topLevelItemCount() > 0)
        m_alarmList->setCurrentItem(m_alarmList->topLevelItem(0));
    m_summary->setText(alarms.isEmpty() ? tr("No alarms.")
                                        : tr("%n alarm(s), %1 not acknowledged.", nullptr, int(alarms.size())).arg(unacknowledged));
    refreshButtons();
}

void HealthPanel::refreshButtons()
{
    m_acknowledge->setEnabled(m_alarmList->currentItem() != nullptr);
    m_acknowledgeAll->setEnabled(!m_alarms.isEmpty());
}

} // namespace dextra
