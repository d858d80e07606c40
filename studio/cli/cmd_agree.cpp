// aubs agree: agreement per action unit between a FACS coding tier of an ELAN file and
// OpenFace's AU presence (or thresholded intensity), or between two coders' tiers.

#include "cli_support.h"

#include "core/annotation/agreement.h"
#include "core/annotation/eaf.h"
#include "core/annotation/facs.h"
#include "core/io/file_error.h"
#include "core/io/format.h"

#include <QCoreApplication>
#include <QJsonObject>
#include <cmath>

namespace {

using namespace aubs;
using namespace aubs::annotation;

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::agree)
};

Tier tierFrom(const QString &path, const QString &name)
{
    QStringList notes;
    const AnnotationSet set = readEaf(path, &notes);
    for (const QString &n : notes)
        cli::printError(QStringLiteral("%1: %2").arg(path, n));
    if (const Tier *t = set.tier(name))
        return *t;
    QStringList names;
    for (const Tier &t : set.tiers)
        names << t.name;
    throw FileError(path, Text::tr("no tier named '%1' (the file has: %2)").arg(name, names.join(QStringLiteral(", "))));
}

QString figure(double v, int decimals = 3)
{
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("-");
}

void printTable(const AgreementReport &r)
{
    cli::printLine(Text::tr("reference: %1   other: %2   frames: %3").arg(r.reference, r.other).arg(r.frames) +
                   (r.excludedFrames > 0 ? Text::tr(" (%1 skipped: tracking failed)").arg(r.excludedFrames) : QString()));
    cli::printLine(QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10")
                       .arg(Text::tr("label"), -12)
                       .arg(Text::tr("name"), -24)
                       .arg(Text::tr("kappa"), 7)
                       .arg(Text::tr("prec"), 6)
                       .arg(Text::tr("recall"), 6)
                       .arg(Text::tr("F1"), 6)
                       .arg(Text::tr("events"), 9)
                       .arg(Text::tr("matched"), 7)
                       .arg(Text::tr("|onset| s"), 9)
                       .arg(Text::tr("|offset| s"), 10));
    for (const LabelAgreement &l : r.labels) {
        const auto n = facs::auNumber(l.label);
        const QString name = n ? QString::fromLatin1(facs::actionUnit(*n)->name) : QString();
        cli::printLine(QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10")
                           .arg(l.label, -12)
                           .arg(name, -24)
                           .arg(figure(l.frames.kappa()), 7)
                           .arg(figure(l.frames.precision()), 6)
                           .arg(figure(l.frames.recall()), 6)
                           .arg(figure(l.frames.f1()), 6)
                           .arg(QStringLiteral("%1/%2").arg(l.events.referenceEvents).arg(l.events.otherEvents), 9)
                           .arg(l.events.matched, 7)
                           .arg(figure(l.events.meanAbsOnsetError), 9)
                           .arg(figure(l.events.meanAbsOffsetError), 10));
    }
}

int run(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("eaf"), Text::tr("ELAN file holding the reference coding."), QStringLiteral("FILE")},
        {QStringLiteral("tier"), Text::tr("The reference tier (FACS labels such as AU12, 12 or 12C)."), QStringLiteral("NAME")},
        {QStringLiteral("openface"), Text::tr("Compare with this OpenFace CSV (AUxx_c presence by default)."), QStringLiteral("FILE")},
        {QStringLiteral("threshold"), Text::tr("With --openface: present where AUxx_r >= X instead of AUxx_c."), QStringLiteral("X")},
        {QStringLiteral("eaf2"), Text::tr("Compare with a second coder's tier in this ELAN file (default: --eaf)."), QStringLiteral("FILE")},
        {QStringLiteral("tier2"), Text::tr("The second coder's tier."), QStringLiteral("NAME")},
        {QStringLiteral("rate"), Text::tr("Frames per second: the frame grid for two coders (default 30); with "
                                    "--openface, overrides the CSV's rate."), QStringLiteral("HZ")},
        {QStringLiteral("json"), Text::tr("Print a JSON object instead of the table.")},
    });
    cli::parseOrExit(parser, QStringLiteral("agree"),
                     Text::tr("Agreement per action unit (or label): frame-wise Cohen's kappa, precision, recall and F1 "
                        "with the first tier as reference, and event-level onset/offset errors of events matched "
                        "by overlap. Either a coding tier against OpenFace (--openface), or two coders' tiers "
                        "(--tier2, optionally in --eaf2). See docs/annotation.md."),
                     args);
    if (!parser.isSet(QStringLiteral("eaf")) || !parser.isSet(QStringLiteral("tier")))
        throw cli::UsageError(Text::tr("--eaf and --tier are required"));
    const bool openFace = parser.isSet(QStringLiteral("openface"));
    if (openFace == parser.isSet(QStringLiteral("tier2")))
        throw cli::UsageError(Text::tr("give either --openface or --tier2"));
    if (!openFace && parser.isSet(QStringLiteral("threshold")))
        throw cli::UsageError(Text::tr("--threshold applies to --openface only"));
    const bool rateSet = parser.isSet(QStringLiteral("rate"));
    const double rate = cli::numberOption(parser, QStringLiteral("rate"), cli::kRateRange, 0);
    const QString eaf = parser.value(QStringLiteral("eaf"));
    const Tier reference = tierFrom(eaf, parser.value(QStringLiteral("tier")));
    AgreementReport report;
    if (openFace) {
        const QString path = parser.value(QStringLiteral("openface"));
        ReadOptions read;
        read.rateOverrideHz = rate;
        const Track track = readTrack(path, Format::OpenFace, read);
        OpenFaceAgreementOptions options;
        if (parser.isSet(QStringLiteral("threshold")))  // OpenFace's intensities run from 0 to 5
            options.intensityThreshold = cli::numberOption(parser, QStringLiteral("threshold"), {0, 5}, 0);
        try {
            report = agreeWithOpenFace(reference, track, options);
        } catch (const std::invalid_argument &e) {
            throw FileError(path, QString::fromUtf8(e.what()));
        }
        report.other = path;
    } else {
        const QString eaf2 = parser.isSet(QStringLiteral("eaf2")) ? parser.value(QStringLiteral("eaf2")) : eaf;
        const Tier other = tierFrom(eaf2, parser.value(QStringLiteral("tier2")));
        try {
            report = agreeBetweenCoders(reference, other, rateSet ? rate : 30.0);
        } catch (const std::invalid_argument &e) {
            throw FileError(eaf2, QString::fromUtf8(e.what()));
        }
    }
    if (parser.isSet(QStringLiteral("json")))
        cli::printJson(QJsonDocument(report.toJson()));
    else
        printTable(report);
    return cli::kExitOk;
}

const aubs::cli::CommandRegistration reg("agree", QT_TRANSLATE_NOOP("aubs::cli::Commands", "agreement per AU: a FACS coding vs OpenFace, or two coders (kappa, F1, onset/offset)"), &run);

}  // namespace
