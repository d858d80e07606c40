#pragma once
// Runs the `aubs` command-line tool as a user would, for the tests of its commands. The test's
// CMakeLists defines AUBS_CLI as the path of the built tool.

#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>

namespace aubs::test {

struct CliRun {
    int exitCode = -1;  // -1 when the tool crashed or did not finish; err says which
    QByteArray out, err;
};

inline CliRun runAubs(const QStringList &args, int timeoutMs = 120000,
                      const QProcessEnvironment &env = QProcessEnvironment::systemEnvironment())
{
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(AUBS_CLI), args);
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return {-1, p.readAllStandardOutput(),
                p.readAllStandardError() + "\naubs " + args.join(QLatin1Char(' ')).toUtf8() + " did not finish in " +
                    QByteArray::number(timeoutMs / 1000) + " s"};
    }
    if (p.exitStatus() != QProcess::NormalExit)
        return {-1, p.readAllStandardOutput(), p.readAllStandardError() + "\naubs crashed"};
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

}  // namespace aubs::test
