#include "widgets/dialogs/ChoiceCombo.h"

#include <QComboBox>

namespace adarpg::widgets {

QStringList reasonerNames() { return {QStringLiteral("offline"), QStringLiteral("openai")}; }

QStringList grounderNames() {
  return {QStringLiteral("embedded"), QStringLiteral("oracle"), QStringLiteral("torchscript"), QStringLiteral("http")};
}

QStringList variantNames() {
  return {QStringLiteral("full"), QStringLiteral("no-prompt"), QStringLiteral("no-affordance")};
}

QComboBox* choiceCombo(const QString& objectName, const QStringList& items, QWidget* parent) {
  auto* c = new QComboBox(parent);
  c->setObjectName(objectName);
  c->addItems(items);
  c->setEditable(false);
  return c;
}

void selectChoice(QComboBox* c, const std::string& value) {
  const QString v = QString::fromStdString(value);
  if (c->findText(v) < 0) c->addItem(v); // a stored value this build does not list: keep it
  c->setCurrentText(v);
}

} // namespace adarpg::widgets
