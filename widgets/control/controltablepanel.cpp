// SPDX-License-Identifier: GPL-3.0-or-later
#include "control/controltablepanel.h"

#include "control/wrappedlabel.h"
#include "dextra/bus/controltable.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

namespace dextra {

namespace {

enum Column { ColAddress, ColName, ColArea, ColRange, ColUnit, ColValue, ColCount };

} // namespace

ControlTablePanel::ControlTablePanel(QWidget *parent)
    : QWidget(parent)
    , m_id(new QSpinBox)
    , m_newId(new QSpinBox)
    , m_read(new QPushButton(tr("Read all")))
    , m_changeId(new QPushButton(tr("Change ID")))
    , m_midpoint(new QPushButton(tr("Midpoint calibration")))
    , m_table(new QTableWidget(0, ColCount))
{
    setObjectName(QStringLiteral("controlTablePanel"));
    m_id->setRange(0, 253);
    m_id->setValue(1);
    m_id->setPrefix(tr("ID "));
    m_newId->setRange(0, 253);
    m_newId->setValue(2);
    m_newId->setPrefix(tr("new ID "));
    m_changeId->setToolTip(tr("Unlock, write the ID, lock at the new ID. Refused if the new ID already answers: "
                              "have only this servo on the bus."));
    m_midpoint->setToolTip(tr("Torque off, wait until still, then the present position becomes 2048 (register 40 = 128)."));
    connect(m_read, &QPushButton::clicked, this, &ControlTablePanel::readAll);
    connect(m_changeId, &QPushButton::clicked, this, [this] { Q_EMIT changeIdRequested(m_id->value(), m_newId->value()); });
    connect(m_midpoint, &QPushButton::clicked, this, [this] { Q_EMIT midpointRequested(m_id->value()); });

    m_table->setHorizontalHeaderLabels({tr("Address"), tr("Register"), tr("Area"), tr("Range"), tr("Unit"), tr("Value")});
    m_table->verticalHeader()->setVisible(false);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    const std::vector<sts::Register> &regs = sts::controlTable();
    m_table->setRowCount(int(regs.size()));
    for (int row = 0; row < int(regs.size()); ++row) {
        const sts::Register &r = regs[std::size_t(row)];
        const auto cell = [](const QString &text) {
            auto *item = new QTableWidgetItem(text);
            item->setFlags(item->flags() & ~Qt::ItemIsEditable);
            return item;
        };
        m_table->setItem(row, ColAddress, cell(QString::number(r.address)));
        m_table->setItem(row, ColName, cell(QString::fromLatin1(r.name)));
        m_table->setItem(row, ColArea, cell((r.area == sts::Area::Eeprom ? tr("EEPROM") : tr("RAM"))
                                            + (r.writable() ? QString() : tr(", read-only"))));
        m_table->setItem(row, ColRange, cell(QStringLiteral("%1 … %2").arg(r.minimum).arg(r.maximum)));
        m_table->setItem(row, ColUnit, cell(QString::fromLatin1(r.unit)));
        auto *value = new QTableWidgetItem(QStringLiteral("—"));
        if (!r.writable())
            value->setFlags(value->flags() & ~Qt::ItemIsEditable);
        value->setData(Qt::UserRole, int(r.address));
        m_table->setItem(row, ColValue, value);
    }
    connect(m_table, &QTableWidget::itemChanged, this, &ControlTablePanel::onEdited);

    auto *top = new QHBoxLayout;
    top->addWidget(m_id);
    top->addWidget(m_read);
    top->addStretch();
    top->addWidget(m_newId);
    top->addWidget(m_changeId);
    top->addWidget(m_midpoint);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(m_table, 1);
    layout->addWidget(wrappedLabel(tr("EEPROM writes are done unlocked and locked again, only when the value differs, "
                                      "and are read back. Switch torque off before changing limits or the offset.")));
    setLinkUp(false);
}

int ControlTablePanel::servoId() const
{
    return m_id->value();
}

void ControlTablePanel::setLinkUp(bool up)
{
    for (QWidget *w : std::initializer_list<QWidget *>{m_read, m_changeId, m_midpoint, m_table})
        w->setEnabled(up);
}

void ControlTablePanel::readAll()
{
    for (const sts::Register &r : sts::controlTable())
        Q_EMIT readRequested(m_id->value(), r.address);
}

void ControlTablePanel::showValue(int id, int address, int value)
{
    if (id != m_id->value())
        return;
    for (int row = 0; row < m_table->rowCount(); ++row) {
        QTableWidgetItem *item = m_table->item(row, ColValue);
        if (item->data(Qt::UserRole).toInt() == address) {
            m_filling = true;
            item->setText(QString::number(value));
            m_filling = false;
            return;
        }
    }
}

void ControlTablePanel::onEdited(QTableWidgetItem *item)
{
    if (m_filling || item->column() != ColValue)
        return;
    bool ok = false;
    const int value = item->text().trimmed().toInt(&ok);
    const int address = item->data(Qt::UserRole).toInt();
    if (!ok) {
        Q_EMIT readRequested(m_id->value(), address); // restore what the servo holds
        return;
    }
    Q_EMIT writeRequested(m_id->value(), address, value);
}

} // namespace dextra
