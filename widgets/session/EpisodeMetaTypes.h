#pragma once
/// The episode types that the console's signals carry (EpisodeWorker.h registers them for
/// queued connections). Every header whose signals name one includes this one, so its moc
/// output sees the declarations whatever the order the moc files are compiled in.
#include "core/episode/Episode.h"

#include <QMetaType>

Q_DECLARE_METATYPE(adarpg::EpisodeRecord)
Q_DECLARE_METATYPE(adarpg::SkillEvent)
Q_DECLARE_METATYPE(adarpg::Stage)
Q_DECLARE_METATYPE(adarpg::SceneSnapshot)
