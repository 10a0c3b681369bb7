#pragma once
/// The backend choices the console offers (Settings and New episode list the same ones) and a
/// combo box of fixed names that keeps a stored value the build does not list.
#include <QStringList>

#include <string>

class QComboBox;
class QWidget;

namespace adarpg::widgets {

QStringList reasonerNames(); ///< offline, openai
QStringList grounderNames(); ///< embedded, oracle, torchscript, http
QStringList variantNames();  ///< full, no-prompt, no-affordance

/// A non-editable combo named `objectName` offering `items`.
QComboBox* choiceCombo(const QString& objectName, const QStringList& items, QWidget* parent);
/// Selects `value`, adding it first when the combo does not offer it.
void selectChoice(QComboBox* combo, const std::string& value);

} // namespace adarpg::widgets
