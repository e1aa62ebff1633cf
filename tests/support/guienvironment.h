// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QSettings>
#include <QTemporaryDir>

/**
 * For a widget test's or a GUI benchmark's main(), before its QApplication: the offscreen
 * platform unless one is chosen, and QSettings in a throw-away folder for as long as this lives,
 * so a run never touches the user's settings nor depends on them.
 */
class ThrowAwayGuiEnvironment
{
public:
    ThrowAwayGuiEnvironment()
    {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_settings.path());
    }

private:
    QTemporaryDir m_settings;
};
