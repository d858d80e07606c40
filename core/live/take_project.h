#pragma once
// The .aubs project of a recorded take: each phone's take as ground truth and the camera's video,
// aligned on the host clock they were all stamped with (the video's offset is the time from the
// first blend-shape row to its first frame), so that the studio opens the take as it happened.

#include "core/project/project.h"

#include <QString>
#include <QStringList>

namespace aubs::live {

// The project of a take: subjectDirs are take folders (take_writer.h), video the camera's AVI
// (empty for none) and videoStamps its video_frames.csv. Throws FileError.
Project takeProject(const QStringList &subjectDirs, const QString &video = {}, const QString &videoStamps = {});

// Writes takeProject() as <takeDir>/take.aubs (its path in *path) and returns it. Throws FileError.
Project writeTakeProject(const QString &takeDir, const QStringList &subjectDirs, const QString &video = {},
                         const QString &videoStamps = {}, QString *path = nullptr);

}  // namespace aubs::live
