// SPDX-License-Identifier: GPL-3.0-or-later
#include "shell/handworkspaces.h"

#include "design/analysisplots.h"
#include "control/controlworkspace.h"
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "design/designworkspace.h"
#include "shell/mainwindow.h"
#include "play/playworkspace.h"

#include "dextra/design/operatingpoint.h"
#include "dextra/bus/handconnection.h"
#include "dextra/sim/link.h"

#include <QEvent>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QScrollArea>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QToolBar>

namespace dextra {

namespace {

/**
 * A workspace's scroll area with one of its lines pinned below the scrolled part: a status or
 * summary that must stay in sight on a small screen (1280×800) however far the page scrolls.
 */
class PinnedFooterScrollArea : public QScrollArea
{
public:
    PinnedFooterScrollArea(QWidget *page, QWidget *footer)
        : m_footer(footer)
    {
        setWidgetResizable(true);
        setFrameShape(QFrame::NoFrame);
        setWidget(page);
        if (m_footer) {
            m_footer->setParent(this); // out of the page's layout, into the margin below the viewport
            m_footer->show();
            layoutFooter();
        }
    }

protected:
    bool event(QEvent *e) override
    {
        // The footer's text changed (its size hint posts a layout request to us, its parent).
        if (e->type() == QEvent::LayoutRequest && m_footer)
            layoutFooter();
        return QScrollArea::event(e);
    }
    void resizeEvent(QResizeEvent *e) override
    {
        QScrollArea::resizeEvent(e);
        layoutFooter();
    }

private:
    void layoutFooter()
    {
        constexpr int kMargin = 6;
        const int width = std::max(0, this->width() - 2 * kMargin);
        const int height = m_footer->hasHeightForWidth() ? m_footer->heightForWidth(width) : m_footer->sizeHint().height();
        setViewportMargins(0, 0, 0, height + 2 * kMargin);
        m_footer->setGeometry(kMargin, this->height() - height - kMargin, width, height);
    }

    QWidget *m_footer;
};

/// Pushes the design's calibrations and operating point into both workspaces: Control
/// calibrates at the start angle Play throws from and the firmware header exports.
void syncDesign(const DesignModel &model, ControlWorkspace &control, PlayWorkspace &play)
{
    const DesignDocument &doc = model.state().document;
    const std::vector<MotorCalibration> motors = handMotors(doc);
    control.setCalibrations(QList<MotorCalibration>(motors.begin(), motors.end()));
    control.setDesignDocument(doc);
    const DesignAnalysis &a = model.analysis();
    const QString why = a.valid ? a.operatingPointError : a.error;
    control.setOperatingPoint(a.operatingPoint, why);
    play.setOperatingPoint(a.operatingPoint, why);
}

} // namespace

HandWorkspaces installHandWorkspaces(MainWindow &window)
{
    HandWorkspaces w;
    w.connection = new HandConnection(sim::linkFactory(SimTransport::Clock::RealTime), &window);
    w.control = new ControlWorkspace(w.connection);
    w.play = new PlayWorkspace;
    w.play->setHandConnection(w.connection);
    // In scroll areas: their many controls must not force the window wider than a laptop screen.
    // The Control status line and Play's latency summary stay in sight below the scrolled page.
    window.addWorkspace(new PinnedFooterScrollArea(w.control, w.control->findChild<QLabel *>(QStringLiteral("status"))),
                        MainWindow::tr("Control"));
    window.addWorkspace(new PinnedFooterScrollArea(w.play, w.play->findChild<QLabel *>(QStringLiteral("latencySummary"))),
                        MainWindow::tr("Play"));
    DesignModel *model = window.design()->model();

    const auto sync = [model, w] { syncDesign(*model, *w.control, *w.play); };
    QObject::connect(model, &DesignModel::analysisChanged, w.control, sync);
    sync();

    QObject::connect(w.control, &ControlWorkspace::calibrationsChanged, model,
                     [model](const QList<MotorCalibration> &calibrations) {
                         DesignState next = model->state();
                         next.document.motors.assign(calibrations.begin(), calibrations.end());
                         model->apply(next, MainWindow::tr("Calibrate motors"));
                     });

    // The live twin follows motor 1 (index and middle fingers), the design's own lever.
    QObject::connect(w.control, &ControlWorkspace::leverAngleMeasured, &window, [&window](int motor, double thetaA) {
        if (motor != 0)
            return;
        window.design()->canvas()->setMeasuredAngle(thetaA);
        window.design()->plots()->setMeasuredAngle(thetaA);
    });
    QObject::connect(w.control, &ControlWorkspace::connectionChanged, &window, [&window](bool connected) {
        if (!connected) {
            window.design()->canvas()->setMeasuredAngle(std::nullopt);
            window.design()->plots()->setMeasuredAngle(std::nullopt);
        }
    });

    // The link's state in every workspace: a permanent part of the status bar.
    auto *linkState = new QLabel;
    linkState->setObjectName(QStringLiteral("handLink"));
    auto *linkButton = new QPushButton(MainWindow::tr("Connect"));
    linkButton->setObjectName(QStringLiteral("handLinkButton"));
    linkButton->setFlat(true);
    linkButton->setToolTip(MainWindow::tr("Connect to the port chosen in the Control workspace, or disconnect"));
    window.statusBar()->addPermanentWidget(linkState);
    window.statusBar()->addPermanentWidget(linkButton);
    HandConnection *connection = w.connection;
    const auto showLink = [connection, linkState, linkButton] {
        if (connection->isConnected()) {
            linkState->setText(MainWindow::tr("Hand: %1 (%2)").arg(connection->description(), connection->port()));
            linkState->setStyleSheet(QStringLiteral("color: #2e7d32;"));
            linkButton->setText(MainWindow::tr("Disconnect"));
        } else {
            linkState->setText(MainWindow::tr("Hand: not connected"));
            linkState->setStyleSheet(QString());
            linkButton->setText(MainWindow::tr("Connect"));
        }
    };
    QObject::connect(connection, &HandConnection::stateChanged, linkState, showLink);
    QObject::connect(linkButton, &QPushButton::clicked, w.control, &ControlWorkspace::toggleConnection);
    showLink();

    const auto show = [&window](const QString &text) { window.statusBar()->showMessage(text, 8000); };
    QObject::connect(w.control, &ControlWorkspace::statusMessage, &window, show);
    QObject::connect(w.play, &PlayWorkspace::statusMessage, &window, show);

    QObject::connect(w.play, &PlayWorkspace::exhibitionModeChanged, &window, [&window](bool on) {
        window.menuBar()->setVisible(!on);
        window.statusBar()->setVisible(!on);
        window.workspaces()->tabBar()->setVisible(!on);
        for (QToolBar *bar : window.findChildren<QToolBar *>())
            bar->setVisible(!on);
    });
    return w;
}

} // namespace dextra
