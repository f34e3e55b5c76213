#include "app/tour_study.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

namespace automode::studio {

QString write_tour_study(const QString& dir, const QString& resources, QString* error) {
  const QString source = resources + QStringLiteral("/studies/study-b-reduced.json");
  QFile in(source);
  const QJsonDocument doc = in.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(in.readAll()) : QJsonDocument();
  if (!doc.isObject()) {
    *error = source + QStringLiteral(": cannot read the study");
    return {};
  }
  QJsonObject study = doc.object();
  study["name"] = QStringLiteral("study-b-tour");
  study["description"] = QStringLiteral("The reduced Study B made by the screenshot tour: Chocolate at its minimum budget, "
                                        "Vanilla with 300 runs, the recorded C-Human designs, 5 runs per environment.");
  const QString designs = QFileInfo(resources + QStringLiteral("/studies/designs")).absoluteFilePath();
  QJsonArray methods;
  for (const QJsonValue& v : study["methods"].toArray()) {
    QJsonObject m = v.toObject();
    const QString kind = m["kind"].toString();
    if (kind == "chocolate") m["budget"] = 900;
    if (kind == "vanilla") m["budget"] = 300;
    if (m.contains("designs")) {
      QJsonObject files = m["designs"].toObject();
      for (const QString& task : files.keys()) files[task] = designs + "/" + QFileInfo(files[task].toString()).fileName();
      m["designs"] = files;
    }
    methods.append(m);
  }
  study["methods"] = methods;
  QJsonObject budgets = study["budgets"].toObject();
  budgets["automatic_runs"] = 900;
  study["budgets"] = budgets;
  QJsonObject assessment = study["assessment"].toObject();
  assessment["runs"] = 5;
  study["assessment"] = assessment;
  const QString path = QDir(dir).filePath("study-b-tour.json");
  QSaveFile out(path);
  if (!out.open(QIODevice::WriteOnly) || out.write(QJsonDocument(study).toJson()) < 0 || !out.commit()) {
    *error = path + QStringLiteral(": cannot write");
    return {};
  }
  return path;
}


}  // namespace automode::studio
