// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

class QPushButton;
class QSpinBox;
class QTableWidget;
class QTableWidgetItem;

namespace dextra {

/**
 * A servo's control table (docs/protocol.md §4): every named register with address, area,
 * access, range and unit; values read from the servo; writable values editable in place. An
 * edit of an EEPROM register is written by the bus with unlock → write → lock and read back
 * (BusController::writeRegister); the cell shows the value read back. Also: change ID (refused
 * when the new ID answers) and midpoint calibration. Asks only; the workspace sends.
 */
class ControlTablePanel : public QWidget
{
    Q_OBJECT

public:
    explicit ControlTablePanel(QWidget *parent = nullptr);

    void setLinkUp(bool up);
    int servoId() const;
    /// A value read from the servo (BusWorker::registerRead).
    void showValue(int id, int address, int value);
    QTableWidget *table() const { return m_table; }

Q_SIGNALS:
    void readRequested(int id, int address);
    void writeRequested(int id, int address, int value);
    void changeIdRequested(int oldId, int newId);
    void midpointRequested(int id);

private:
    void readAll();
    void onEdited(QTableWidgetItem *item);

    QSpinBox *m_id;
    QSpinBox *m_newId;
    QPushButton *m_read;
    QPushButton *m_changeId;
    QPushButton *m_midpoint;
    QTableWidget *m_table;
    bool m_filling = false;
};

} // namespace dextra
