// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-cli: the scriptable face of the core. `dextra-cli help` lists the subcommands.
#include "cli.h"

#include <QCoreApplication>

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("dextra-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(DEXTRA_VERSION));
    return dextra::cli::run(QCoreApplication::arguments());
}
