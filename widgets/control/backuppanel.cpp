// SPDX-License-Identifier: GPL-3.0-or-later
#include "control/backuppanel.h"

#include "dextra/bus/configrestore.h"
#include "dextra/bus/handconnection.h"

#include <QCoreApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <map>
#include <memory>
#include <utility>

namespace dextra {

namespace {

const QString kSource = QStringLiteral("backup");
constexpr int kScanLast = 20; ///< the IDs Back up… looks for, like the workspace's Scan

/// Runs `work` on the GUI thread if `self` still exists (from the bus thread).
template<typename F>
void onGui(const QPointer<BackupPanel> &self, F work)
{
    QMetaObject::invokeMethod(QCoreApplication::instance(), [self, work = std::move(work)]() mutable {
        if (self)
            work(*self);
    });
}

QString servoList(const ConfigBackup &b)
{
    QStringList ids;
    for (const ServoBackup &s : b.servos)
        ids << QString::number(s.id);
    return ids.join(QStringLiteral(", "));
}

} // namespace

BackupPanel::BackupPanel(HandConnection *hand, QWidget *parent)
    : QWidget(parent)
    , m_hand(hand)
{
    setObjectName(QStringLiteral("backupPanel"));
    m_backUp = new QPushButton(tr("Back up…"));
    m_backUp->setObjectName(QStringLiteral("backUp"));
    m_backUp->setToolTip(tr("Save every register of every servo found (IDs 0…%1) to a file").arg(kScanLast));
    m_open = new QPushButton(tr("Open…"));
    m_open->setObjectName(QStringLiteral("openBackup"));
    m_compareLive = new QPushButton(tr("Compare with the servos"));
    m_compareLive->setObjectName(QStringLiteral("compareLive"));
    m_compareFile = new QPushButton(tr("Compare with a file…"));
    m_compareFile->setObjectName(QStringLiteral("compareFile"));
    m_restore = new QPushButton(tr("Restore selected…"));
    m_restore->setObjectName(QStringLiteral("restoreSelected"));
    m_restore->setToolTip(tr("Write the ticked registers of the backup to the servos: torque off, then per register "
                             "unlock, write, lock and read back; ID and baud changes last"));
    connect(m_backUp, &QPushButton::clicked, this, &BackupPanel::backUp);
    connect(m_open, &QPushButton::clicked, this, &BackupPanel::open);
    connect(m_compareLive, &QPushButton::clicked, this, &BackupPanel::compareWithLive);
    connect(m_compareFile, &QPushButton::clicked, this, &BackupPanel::compareWithFile);
    connect(m_restore, &QPushButton::clicked, this, &BackupPanel::restoreSelected);
    auto *buttons = new QHBoxLayout;
    for (QPushButton *b : {m_backUp, m_open, m_compareLive, m_compareFile, m_restore})
        buttons->addWidget(b);
    buttons->addStretch();

    m_loaded = new QLabel(tr("No backup loaded."));
    m_loaded->setObjectName(QStringLiteral("loadedBackup"));
    m_loaded->setWordWrap(true);
    m_table = new QTableWidget(0, ColumnCount);
    m_table->setObjectName(QStringLiteral("differences"));
    m_table->setHorizontalHeaderLabels({tr("servo"), tr("register"), tr("address"), tr("area"), tr("backup"), tr("compared")});
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setMinimumHeight(140);
    m_progress = new QProgressBar;
    m_progress->setObjectName(QStringLiteral("restoreProgress"));
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_result = new QLabel;
    m_result->setObjectName(QStringLiteral("backupResult"));
    m_result->setWordWrap(true);
    m_result->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(buttons);
    layout->addWidget(m_loaded);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_progress);
    layout->addWidget(m_result);

    if (m_hand)
        connect(m_hand, &HandConnection::stateChanged, this, [this] { updateButtons(); });
    updateButtons();
}

void BackupPanel::setPathProviders(std::function<QString()> savePath, std::function<QString()> openPath)
{
    m_savePath = std::move(savePath);
    m_openPath = std::move(openPath);
}

void BackupPanel::updateButtons()
{
    const bool link = m_hand && m_hand->isConnected() && !m_busy;
    m_backUp->setEnabled(link);
    m_open->setEnabled(!m_busy);
    m_compareLive->setEnabled(link && m_backup);
    m_compareFile->setEnabled(!m_busy && m_backup);
    m_restore->setEnabled(link && m_live && m_table->rowCount() > 0);
}

void BackupPanel::say(const QString &text, bool bad)
{
    m_result->setText(text);
    m_result->setStyleSheet(bad ? QStringLiteral("color: #c62828;") : QString());
    Q_EMIT message(text);
}

void BackupPanel::setBackup(const ConfigBackup &backup, const QString &path)
{
    m_backup = backup;
    m_backupPath = path;
    m_live = false;
    m_table->setRowCount(0);
    m_loaded->setText(tr("Backup %1: %2, servos %3").arg(QFileInfo(path).fileName(), backup.date, servoList(backup)));
    updateButtons();
}

void BackupPanel::backUp()
{
    const QString path = m_savePath ? m_savePath()
                                    : QFileDialog::getSaveFileName(this, tr("Back up the servos"), QStringLiteral("servos.backup.json"),
                                                                   tr("Servo backups (*.json)"));
    if (path.isEmpty() || !m_hand)
        return;
    m_busy = true;
    updateButtons();
    m_result->setText(tr("Reading every register…"));
    QPointer<BackupPanel> self(this);
    const QString port = m_hand->port();
    m_hand->submit(BusPriority::Wizard, [self, path, port](BusSession &w) {
        auto read = std::make_shared<Result<ConfigBackup>>(Error{});
        const Status s = w.transact([&](BusController &bus) -> Status {
            std::vector<int> ids;
            for (const ServoInfo &info : bus.scan(0, kScanLast))
                ids.push_back(info.id);
            *read = readConfigBackup(bus, ids, port);
            return *read ? Status(Ok{}) : Status(read->error());
        });
        const Status saved = s ? saveConfigBackup(read->value(), path) : s;
        onGui(self, [read, saved, path](BackupPanel &p) {
            p.m_busy = false;
            if (!saved) {
                p.updateButtons();
                return p.say(tr("Backup failed: %1").arg(saved.errorString()), true);
            }
            p.setBackup(read->value(), path);
            p.say(tr("Backed up servos %1 to %2.").arg(servoList(read->value()), path));
        });
    }, kSource);
}

std::optional<std::pair<ConfigBackup, QString>> BackupPanel::chooseBackup(const QString &title)
{
    const QString path = m_openPath ? m_openPath() : QFileDialog::getOpenFileName(this, title, {}, tr("Servo backups (*.json)"));
    if (path.isEmpty())
        return std::nullopt;
    auto loaded = loadConfigBackup(path);
    if (!loaded) {
        say(loaded.errorString(), true);
        return std::nullopt;
    }
    return std::pair{std::move(loaded).value(), path};
}

void BackupPanel::open()
{
    if (auto chosen = chooseBackup(tr("Open a servo backup"))) {
        setBackup(chosen->first, chosen->second);
        say(tr("Opened %1.").arg(chosen->second));
    }
}

void BackupPanel::compareWithFile()
{
    if (!m_backup)
        return;
    if (auto chosen = chooseBackup(tr("Compare with a servo backup")))
        showComparison(chosen->first, QFileInfo(chosen->second).fileName(), false);
}

void BackupPanel::compareWithLive()
{
    if (!m_backup || !m_hand)
        return;
    m_busy = true;
    updateButtons();
    QPointer<BackupPanel> self(this);
    std::vector<int> ids;
    for (const ServoBackup &s : m_backup->servos)
        ids.push_back(s.id);
    const QString port = m_hand->port();
    m_hand->submit(BusPriority::Wizard, [self, ids, port](BusSession &w) {
        auto live = std::make_shared<Result<ConfigBackup>>(Error{});
        (void)w.transact([&](BusController &bus) -> Status {
            *live = readConfigBackup(bus, ids, port);
            return *live ? Status(Ok{}) : Status(live->error());
        });
        onGui(self, [live](BackupPanel &p) {
            p.m_busy = false;
            if (!*live) {
                p.updateButtons();
                return p.say(tr("Comparing with the servos failed: %1").arg(live->errorString()), true);
            }
            p.showComparison(live->value(), tr("the servos"), true);
        });
    }, kSource);
}

void BackupPanel::showComparison(const ConfigBackup &other, const QString &otherName, bool live)
{
    m_live = live;
    const std::vector<RegisterDifference> diff = diffConfigBackups(*m_backup, other);
    m_table->setHorizontalHeaderItem(ColOther, new QTableWidgetItem(otherName));
    m_table->setRowCount(int(diff.size()));
    const auto text = [](const std::optional<int> &v) { return v ? QString::number(*v) : QStringLiteral("—"); };
    for (int row = 0; row < int(diff.size()); ++row) {
        const RegisterDifference &d = diff[std::size_t(row)];
        auto *servo = new QTableWidgetItem(QString::number(d.id));
        // Only what a restore can write is ticked, and only against the live servos.
        const bool restorable = live && d.left && d.right && isRestorableRegister(*d.reg);
        servo->setFlags(restorable ? Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable
                                   : Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        if (restorable)
            servo->setCheckState(Qt::Checked);
        else if (live)
            servo->setToolTip(tr("Not restored: read-only, the servo's state (torque, goal, lock) or absent on one side"));
        m_table->setItem(row, ColServo, servo);
        m_table->setItem(row, ColRegister, new QTableWidgetItem(QLatin1String(d.reg->name)));
        m_table->setItem(row, ColAddress, new QTableWidgetItem(QString::number(d.reg->address)));
        m_table->setItem(row, ColArea, new QTableWidgetItem(d.reg->area == sts::Area::Eeprom ? tr("EEPROM") : tr("RAM")));
        m_table->setItem(row, ColBackup, new QTableWidgetItem(text(d.left)));
        m_table->setItem(row, ColOther, new QTableWidgetItem(text(d.right)));
    }
    m_table->resizeColumnsToContents();
    updateButtons();
    const QString verdict = diff.empty() ? tr("The backup and %1 hold the same configuration.").arg(otherName)
                                         : tr("Registers that differ between the backup and %1: %2.").arg(otherName).arg(diff.size());
    // After a restore its report stays first.
    const QString restored = std::exchange(m_restoreSummary, QString());
    say(restored.isEmpty() ? verdict : restored + QLatin1Char('\n') + verdict, m_restoreFailed);
    m_restoreFailed = false;
}

void BackupPanel::restoreSelected()
{
    if (!m_backup || !m_hand || !m_live)
        return;
    std::map<int, QStringList> selection;
    QStringList servos;
    int count = 0;
    for (int row = 0; row < m_table->rowCount(); ++row) {
        const QTableWidgetItem *servo = m_table->item(row, ColServo);
        if (!(servo->flags() & Qt::ItemIsUserCheckable) || servo->checkState() != Qt::Checked)
            continue;
        const int id = servo->text().toInt();
        selection[id] << m_table->item(row, ColRegister)->text();
        if (!servos.contains(servo->text()))
            servos << servo->text();
        ++count;
    }
    if (count == 0)
        return say(tr("Tick the registers to restore first."), true);
    QMessageBox confirm(QMessageBox::Warning, tr("Restore registers"),
                        tr("Write %n register(s) of the backup to the servos (IDs %1)?\n\nEach servo's torque is switched off "
                           "first; EEPROM registers are unlocked, written, locked and read back; ID and baud changes come last.",
                           nullptr, count)
                            .arg(servos.join(QStringLiteral(", "))),
                        QMessageBox::Yes | QMessageBox::Cancel, this);
    confirm.setObjectName(QStringLiteral("restoreConfirm"));
    confirm.setDefaultButton(QMessageBox::Cancel);
    if (confirm.exec() != QMessageBox::Yes)
        return;
    m_busy = true;
    updateButtons();
    m_progress->setRange(0, count);
    m_progress->setValue(0);
    m_result->setText(tr("Restoring…"));
    QPointer<BackupPanel> self(this);
    const ConfigBackup backup = *m_backup;
    m_hand->submit(BusPriority::Wizard, [self, backup, selection](BusSession &w) {
        RestoreOptions options;
        options.selection = selection;
        options.progress = [self](int done, int total) {
            onGui(self, [done, total](BackupPanel &p) {
                p.m_progress->setRange(0, total);
                p.m_progress->setValue(done);
            });
        };
        const RestoreReport report = w.restoreBackup(backup, options);
        onGui(self, [report](BackupPanel &p) { p.restoreDone(report); });
    }, kSource);
}

void BackupPanel::restoreDone(const RestoreReport &report)
{
    m_busy = false;
    if (report.ok)
        m_progress->setValue(m_progress->maximum());
    say(report.summary(), !report.ok);
    updateButtons();
    // What the servos hold now, against the backup (also after a failure: what was written).
    if (m_hand && m_hand->isConnected()) {
        m_restoreSummary = report.summary();
        m_restoreFailed = !report.ok;
        compareWithLive();
    }
}

} // namespace dextra
