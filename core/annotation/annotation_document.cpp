#include "core/annotation/annotation_document.h"

#include <QCoreApplication>
#include <cmath>

namespace aubs::annotation {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::annotation::AnnotationDocument)
};

QString noTier(const QString &name)
{
    return Text::tr("There is no tier named '%1'.").arg(name);
}

}  // namespace

AnnotationDocument::AnnotationDocument(QObject *parent) : QObject(parent) {}

QString AnnotationDocument::validate(const Tier &tier, const Annotation &a) const
{
    if (!std::isfinite(a.start) || !std::isfinite(a.end))
        return Text::tr("Annotation times must be finite numbers.");
    if (a.end < a.start)
        return Text::tr("An annotation cannot end (%1 s) before it starts (%2 s).").arg(a.end).arg(a.start);
    if (tier.kind == TierKind::Point && a.end != a.start)
        return Text::tr("Tier '%1' holds points: start and end must be equal.").arg(tier.name);
    if (tier.kind != TierKind::Point && a.end == a.start)
        return Text::tr("Tier '%1' holds intervals: an annotation needs a duration.").arg(tier.name);
    if (a.apex && (tier.kind != TierKind::Facs || *a.apex < a.start || *a.apex > a.end))
        return Text::tr("An apex must lie between onset and offset of a FACS event.");
    if (!a.intensity.isNull() &&
        (tier.kind != TierKind::Facs || a.intensity < QLatin1Char('A') || a.intensity > QLatin1Char('E')))
        return Text::tr("Intensity is one of FACS's letters A-E, on FACS tiers only.");
    if (a.value && !std::isfinite(*a.value))
        return Text::tr("An annotation's value must be a finite number.");
    if (const ControlledVocabulary *cv = m_set.vocabularyOf(tier); cv && !cv->entryByLabel(a.label))
        return Text::tr("'%1' is not in the vocabulary '%2' of tier '%3'.").arg(a.label, cv->id, tier.name);
    return {};
}

void AnnotationDocument::insertRaw(const QString &tier, const Annotation &a)
{
    m_set.tier(tier)->insert(a);
    emit tierChanged(tier);
}

void AnnotationDocument::removeRaw(const QString &tier, AnnotationId id)
{
    Tier *t = m_set.tier(tier);
    t->removeAt(t->indexOf(id));
    emit tierChanged(tier);
}

EditResult AnnotationDocument::addTier(Tier tier, int index)
{
    if (tier.name.trimmed().isEmpty())
        return EditResult::failed(Text::tr("A tier needs a name."));
    if (m_set.tier(tier.name))
        return EditResult::failed(Text::tr("A tier named '%1' exists already.").arg(tier.name));
    if (!tier.vocabulary.isEmpty() && !m_set.vocabulary(tier.vocabulary))
        return EditResult::failed(Text::tr("There is no vocabulary '%1'.").arg(tier.vocabulary));
    for (const Annotation &a : tier.annotations())
        if (const QString why = validate(tier, a); !why.isEmpty())
            return EditResult::failed(why);
    if (index < 0 || index > m_set.tiers.size())
        index = int(m_set.tiers.size());
    // Fresh ids once, here, so redo restores the very same annotations.
    std::vector<Annotation> list = tier.annotations();
    for (Annotation &a : list)
        a.id = m_set.takeId();
    tier.assign(std::move(list));
    const QString name = tier.name;
    Edit e;
    e.text = Text::tr("Add tier %1").arg(name);
    e.redo = [this, tier, index] {
        m_set.tiers.insert(index, tier);
        emit tiersChanged();
    };
    e.undo = [this, index] {
        m_set.tiers.removeAt(index);
        emit tiersChanged();
    };
    e.redo();
    return {e, {}};
}

EditResult AnnotationDocument::removeTier(const QString &name)
{
    const int index = m_set.tierIndex(name);
    if (index < 0)
        return EditResult::failed(noTier(name));
    for (const Tier &t : m_set.tiers)
        if (t.parent == name)
            return EditResult::failed(Text::tr("Tier '%1' depends on '%2': remove it first.").arg(t.name, name));
    const Tier saved = m_set.tiers[index];
    Edit e;
    e.text = Text::tr("Remove tier %1").arg(name);
    e.redo = [this, index] {
        m_set.tiers.removeAt(index);
        emit tiersChanged();
    };
    e.undo = [this, saved, index] {
        m_set.tiers.insert(index, saved);
        emit tiersChanged();
    };
    e.redo();
    return {e, {}};
}

EditResult AnnotationDocument::renameTier(const QString &name, const QString &newName)
{
    if (!m_set.tier(name))
        return EditResult::failed(noTier(name));
    if (newName.trimmed().isEmpty())
        return EditResult::failed(Text::tr("A tier needs a name."));
    if (m_set.tier(newName))
        return EditResult::failed(Text::tr("A tier named '%1' exists already.").arg(newName));
    // Dependent tiers follow their parent's name.
    auto rename = [this](const QString &from, const QString &to) {
        m_set.tier(from)->name = to;
        for (Tier &t : m_set.tiers)
            if (t.parent == from)
                t.parent = to;
        emit tiersChanged();
    };
    Edit e;
    e.text = Text::tr("Rename tier %1 to %2").arg(name, newName);
    e.redo = [rename, name, newName] { rename(name, newName); };
    e.undo = [rename, name, newName] { rename(newName, name); };
    e.redo();
    return {e, {}};
}

EditResult AnnotationDocument::setTierVocabulary(const QString &tierName, const QString &vocabularyId)
{
    const Tier *t = m_set.tier(tierName);
    if (!t)
        return EditResult::failed(noTier(tierName));
    if (!vocabularyId.isEmpty()) {
        const ControlledVocabulary *cv = m_set.vocabulary(vocabularyId);
        if (!cv)
            return EditResult::failed(Text::tr("There is no vocabulary '%1'.").arg(vocabularyId));
        for (const QString &label : t->labels())
            if (!cv->entryByLabel(label))
                return EditResult::failed(
                    Text::tr("Tier '%1' uses '%2', which vocabulary '%3' lacks.").arg(tierName, label, vocabularyId));
    }
    const QString before = t->vocabulary;
    auto apply = [this, tierName](const QString &id) {
        m_set.tier(tierName)->vocabulary = id;
        emit tierChanged(tierName);
    };
    Edit e;
    e.text = Text::tr("Set vocabulary of %1").arg(tierName);
    e.redo = [apply, vocabularyId] { apply(vocabularyId); };
    e.undo = [apply, before] { apply(before); };
    e.redo();
    return {e, {}};
}

EditResult AnnotationDocument::setVocabulary(ControlledVocabulary cv)
{
    if (cv.id.trimmed().isEmpty())
        return EditResult::failed(Text::tr("A vocabulary needs an id."));
    int index = -1;
    for (int i = 0; i < m_set.vocabularies.size(); ++i)
        if (m_set.vocabularies[i].id == cv.id)
            index = i;
    if (index >= 0) {
        for (const Tier &t : m_set.tiers) {
            if (t.vocabulary != cv.id)
                continue;
            for (const QString &label : t.labels())
                if (!cv.entryByLabel(label))
                    return EditResult::failed(
                        Text::tr("Tier '%1' uses '%2': the vocabulary must keep it.").arg(t.name, label));
        }
    }
    const std::optional<ControlledVocabulary> before =
        index >= 0 ? std::optional(m_set.vocabularies[index]) : std::nullopt;
    const int at = index >= 0 ? index : int(m_set.vocabularies.size());
    Edit e;
    e.text = Text::tr("Edit vocabulary %1").arg(cv.id);
    e.redo = [this, cv, at, before] {
        if (before)
            m_set.vocabularies[at] = cv;
        else
            m_set.vocabularies.insert(at, cv);
        emit vocabulariesChanged();
    };
    e.undo = [this, at, before] {
        if (before)
            m_set.vocabularies[at] = *before;
        else
            m_set.vocabularies.removeAt(at);
        emit vocabulariesChanged();
    };
    e.redo();
    return {e, {}};
}

EditResult AnnotationDocument::addAnnotation(const QString &tierName, Annotation a, AnnotationId *id)
{
    const Tier *t = m_set.tier(tierName);
    if (!t)
        return EditResult::failed(noTier(tierName));
    if (const QString why = validate(*t, a); !why.isEmpty())
        return EditResult::failed(why);
    a.id = m_set.takeId();
    if (id)
        *id = a.id;
    Edit e;
    e.text = Text::tr("Add annotation %1").arg(a.label);
    e.redo = [this, tierName, a] { insertRaw(tierName, a); };
    e.undo = [this, tierName, id = a.id] { removeRaw(tierName, id); };
    e.redo();
    return {e, {}};
}

EditResult AnnotationDocument::removeAnnotation(const QString &tierName, AnnotationId id)
{
    const Tier *t = m_set.tier(tierName);
    if (!t)
        return EditResult::failed(noTier(tierName));
    const Annotation *a = t->find(id);
    if (!a)
        return EditResult::failed(Text::tr("Tier '%1' has no annotation %2.").arg(tierName).arg(id));
    Edit e;
    e.text = Text::tr("Remove annotation %1").arg(a->label);
    e.redo = [this, tierName, id] { removeRaw(tierName, id); };
    e.undo = [this, tierName, saved = *a] { insertRaw(tierName, saved); };
    e.redo();
    return {e, {}};
}

EditResult AnnotationDocument::updateAnnotation(const QString &tierName, AnnotationId id, Annotation a)
{
    const Tier *t = m_set.tier(tierName);
    if (!t)
        return EditResult::failed(noTier(tierName));
    const Annotation *old = t->find(id);
    if (!old)
        return EditResult::failed(Text::tr("Tier '%1' has no annotation %2.").arg(tierName).arg(id));
    if (const QString why = validate(*t, a); !why.isEmpty())
        return EditResult::failed(why);
    a.id = id;
    const Annotation before = *old;
    // Remove and insert again: a new start may move it in the sorted order.
    auto replace = [this, tierName, id](const Annotation &with) {
        Tier *tier = m_set.tier(tierName);
        tier->removeAt(tier->indexOf(id));
        tier->insert(with);
        emit tierChanged(tierName);
    };
    Edit e;
    e.text = Text::tr("Edit annotation %1").arg(a.label);
    e.redo = [replace, a] { replace(a); };
    e.undo = [replace, before] { replace(before); };
    e.redo();
    return {e, {}};
}

EditResult AnnotationDocument::replaceAll(AnnotationSet set)
{
    QStringList names;
    for (const Tier &t : set.tiers) {
        if (t.name.trimmed().isEmpty() || names.contains(t.name))
            return EditResult::failed(Text::tr("Tier names must be unique and not empty ('%1').").arg(t.name));
        if (!t.vocabulary.isEmpty() && !set.vocabulary(t.vocabulary))
            return EditResult::failed(Text::tr("Tier '%1' refers to a missing vocabulary '%2'.").arg(t.name, t.vocabulary));
        names.append(t.name);
    }
    // Renumber into this document's id space so ids never collide with ones handed out before.
    // (The id counter itself is never rolled back, hence the field-by-field copies.)
    AnnotationSet fresh;
    fresh.vocabularies = set.vocabularies;
    fresh.media = set.media;
    fresh.eaf = set.eaf;
    for (Tier &t : set.tiers) {
        std::vector<Annotation> list = t.annotations();
        for (Annotation &a : list)
            a.id = m_set.takeId();
        t.assign(std::move(list));
        fresh.tiers.append(t);
    }
    auto apply = [this](const AnnotationSet &s) {
        m_set.tiers = s.tiers;
        m_set.vocabularies = s.vocabularies;
        m_set.media = s.media;
        m_set.eaf = s.eaf;
        emit vocabulariesChanged();
        emit tiersChanged();
    };
    AnnotationSet before;
    before.tiers = m_set.tiers;
    before.vocabularies = m_set.vocabularies;
    before.media = m_set.media;
    before.eaf = m_set.eaf;
    Edit e;
    e.text = Text::tr("Replace annotations");
    e.redo = [apply, fresh] { apply(fresh); };
    e.undo = [apply, before] { apply(before); };
    e.redo();
    return {e, {}};
}

}  // namespace aubs::annotation
