// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/configbackup.h"

#include <QPointer>
#include <QWidget>

#include <functional>
#include <optional>
#include <utility>

class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace dextra {

class HandConnection;
struct RestoreReport;

/**
 * Configuration backups in the Control workspace: Back up… saves every register of every
 * servo a scan of IDs 0…20 finds (configbackup.h); Open… loads a backup; Compare lists the
 * configuration registers that differ between the backup and the live servos, or another
 * backup; Restore selected… writes the ticked rows of a comparison with the live servos
 * back, after a confirmation, through the bus's own restore (restoreConfigBackup()), with a
 * progress bar and what was written. The requests go through the hand's one connection.
 * GUI thread only.
 */
class BackupPanel : public QWidget
{
    Q_OBJECT

public:
    enum Column { ColServo, ColRegister, ColAddress, ColArea, ColBackup, ColOther, ColumnCount };

    explicit BackupPanel(HandConnection *hand, QWidget *parent = nullptr);

    /// Where Back up… writes, and which file Open… and Compare with a file… read (default:
    /// file dialogs); empty = cancelled. For tests.
    void setPathProviders(std::function<QString()> savePath, std::function<QString()> openPath);
    QTableWidget *table() const { return m_table; }
    /// The loaded backup, if any.
    const std::optional<ConfigBackup> &backup() const { return m_backup; }

Q_SIGNALS:
    void message(const QString &text);

private:
    void backUp();
    /// Asks for a backup file (m_openPath) and loads it; nullopt when cancelled or refused (said).
    std::optional<std::pair<ConfigBackup, QString>> chooseBackup(const QString &title);
    void open();
    void compareWithLive();
    void compareWithFile();
    void restoreSelected();
    void setBackup(const ConfigBackup &backup, const QString &path);
    void showComparison(const ConfigBackup &other, const QString &otherName, bool live);
    void restoreDone(const RestoreReport &report);
    void say(const QString &text, bool bad = false);
    void updateButtons();

    QPointer<HandConnection> m_hand;
    std::optional<ConfigBackup> m_backup;
    QString m_backupPath;
    bool m_live = false; ///< the table compares with the live servos (what Restore writes)
    bool m_busy = false; ///< a request is on the bus
    QString m_restoreSummary; ///< the last restore's report, shown with the comparison after it
    bool m_restoreFailed = false;
    QLabel *m_loaded;
    QPushButton *m_backUp;
    QPushButton *m_open;
    QPushButton *m_compareLive;
    QPushButton *m_compareFile;
    QPushButton *m_restore;
    QTableWidget *m_table;
    QProgressBar *m_progress;
    QLabel *m_result;
    std::function<QString()> m_savePath;
    std::function<QString()> m_openPath;
};

} // namespace dextra
