#include "ui/setup/profile_panel.h"

#include <QComboBox>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QStyle>
#include <QVBoxLayout>

#include "ui/setup/field_form.h"
#include "ui/setup/profile_store.h"
#include "ui/widgets/combo_fit.h"

namespace kjosim::ui {

namespace {
/// In the language's number format ("0,453" in German); "C" and English as QString::number.
QString fmt(double v, int digits = 3) {
  return QLocale().toString(v, 'g', digits);
}
}  // namespace

ProfilePanel::ProfilePanel(const ProfileDirs& dirs, QWidget* parent)
    : QWidget(parent), dirs_(dirs) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(8, 8, 8, 8);
  layout->setSpacing(6);

  auto* pick = new QVBoxLayout();  // the list under the title: full width for long names
  auto* pick_label = new QLabel(tr("Patient profile"), this);
  pick_label->setObjectName("panelTitle");
  list_ = new QComboBox(this);
  list_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  list_->setMinimumContentsLength(16);
  list_->setToolTip(tr("Bundled profiles (read-only) and your own profiles"));
  pick_label->setBuddy(list_);
  pick->addWidget(pick_label);
  pick->addWidget(list_, 1);
  layout->addLayout(pick);

  origin_ = new QLabel(this);
  origin_->setObjectName("hint");
  origin_->setWordWrap(true);
  layout->addWidget(origin_);
  description_ = new QLabel(this);
  description_->setWordWrap(true);
  description_->setObjectName("description");
  layout->addWidget(description_);

  auto* buttons = new QHBoxLayout();
  save_ = new QPushButton(tr("Save"), this);
  save_as_ = new QPushButton(tr("Save as…"), this);
  duplicate_ = new QPushButton(tr("Duplicate"), this);
  revert_ = new QPushButton(tr("Revert"), this);
  save_->setToolTip(tr("Write the changes to this user profile (atomically)"));
  save_as_->setToolTip(tr("Save as a new profile in your profile folder"));
  duplicate_->setToolTip(tr("Copy this profile into your profile folder to edit it"));
  revert_->setToolTip(tr("Discard the changes"));
  for (QPushButton* b : {save_, save_as_, duplicate_, revert_}) buttons->addWidget(b);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  locked_ = new QLabel(this);
  locked_->setObjectName("hint");
  locked_->setWordWrap(true);
  layout->addWidget(locked_);

  derived_ = new QLabel(this);
  derived_->setObjectName("derivedBox");
  derived_->setWordWrap(true);
  derived_->setTextFormat(Qt::RichText);
  derived_->setToolTip(
      tr("Plant parameters (the model: docs/model.md §1), derived from the values below (Winter's "
         "anthropometric table), or the direct values when given"));
  layout->addWidget(derived_);

  form_ = new FieldForm(this);
  FieldForm::Options options;
  options.hidden = {"description"};
  options.collapsed = {"overrides", "plant", "sensing"};
  options.context = "profile.";
  form_->build(Profile{}, options);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(form_);
  layout->addWidget(scroll, 1);

  connect(list_, &QComboBox::currentIndexChanged, this, &ProfilePanel::onSelected);
  connect(list_, &QComboBox::activated, this, [this](int index) {
    const QString path = list_->itemData(index).toString();
    if (!path.isEmpty() && path == path_) emit profileChosen(path);
  });
  connect(form_, &FieldForm::edited, this, &ProfilePanel::onEdited);
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString err = save();
    emit message(err.isEmpty() ? tr("Profile saved to %1").arg(path_) : err);
    if (!err.isEmpty()) QMessageBox::warning(this, tr("Profile not saved"), err);
  });
  connect(save_as_, &QPushButton::clicked, this, [this] {
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Save profile as"), tr("Profile name:"),
                                               QLineEdit::Normal, profile().name.c_str(), &ok);
    if (!ok || name.trimmed().isEmpty()) return;
    const QString err = saveAs(name.trimmed());
    emit message(err.isEmpty() ? tr("Profile saved to %1").arg(path_) : err);
    if (!err.isEmpty()) QMessageBox::warning(this, tr("Profile not saved"), err);
  });
  connect(duplicate_, &QPushButton::clicked, this, [this] {
    const QString err = duplicate();
    emit message(err.isEmpty() ? tr("Copy saved to %1").arg(path_) : err);
    if (!err.isEmpty()) QMessageBox::warning(this, tr("Profile not duplicated"), err);
  });
  connect(revert_, &QPushButton::clicked, this,
          [this] { loadIntoForm(loaded_, path_, origin_->text()); });

  reloadList();
}

void ProfilePanel::reloadList(const QString& select_path) {
  const QString keep = select_path.isEmpty() ? path_ : select_path;
  selecting_ = true;
  list_->clear();
  for (const ProfileEntry& e : listProfiles(dirs_)) {
    const QString path = QString::fromStdString(e.path);
    QString text =
        e.profile ? QString::fromStdString(e.profile->name) : QString::fromStdString(e.name);
    text += e.bundled ? tr("  (bundled)") : tr("  (mine)");
    if (!e.profile) text += tr("  invalid");
    list_->addItem(text, path);
    const int i = list_->count() - 1;
    list_->setItemData(i, e.profile ? path : QString::fromStdString(e.problem), Qt::ToolTipRole);
    if (!e.profile) {
      // An invalid file is listed (so the user knows it exists) but cannot be picked.
      list_->setItemData(i, 0, Qt::UserRole - 1);
    }
  }
  selecting_ = false;
  fitComboPopup(list_);  // the popup shows every name in full
  const int i = list_->findData(keep);
  if (i >= 0) {
    if (list_->currentIndex() == i) {
      onSelected(i);
    } else {
      list_->setCurrentIndex(i);
    }
  } else if (path_.isEmpty() && list_->count() > 0) {
    const int ref =
        list_->findData(QString::fromStdString(dirs_.bundled) + "/reference-adult.json");
    list_->setCurrentIndex(ref >= 0 ? ref : 0);
  }
}

bool ProfilePanel::selectProfile(const QString& name_or_path) {
  for (int i = 0; i < list_->count(); ++i) {
    const QString path = list_->itemData(i).toString();
    if (path == name_or_path || QFileInfo(path).completeBaseName() == name_or_path ||
        QFileInfo(path).absoluteFilePath() == QFileInfo(name_or_path).absoluteFilePath()) {
      if (list_->currentIndex() == i) {
        onSelected(i);
      } else {
        list_->setCurrentIndex(i);
      }
      return path_ == path;
    }
  }
  return false;
}

void ProfilePanel::onSelected(int index) {
  if (selecting_ || index < 0) return;
  const QString path = list_->itemData(index).toString();
  if (path.isEmpty()) return;  // the session's own profile: already in the form
  if (modified_ && isVisible() &&
      QMessageBox::question(this, tr("Discard changes?"),
                            tr("The profile has unsaved changes. Discard them?")) !=
          QMessageBox::Yes) {
    selecting_ = true;
    list_->setCurrentIndex(list_->findData(path_));
    selecting_ = false;
    return;
  }
  Problems problems;
  auto p = loadProfile(path.toStdString(), problems);
  if (!p) {
    emit message(problems.empty() ? tr("Cannot read %1").arg(path)
                                  : QString::fromStdString(problems.front().str()));
    return;
  }
  const bool bundled = isBundledPath(path, dirs_);
  selecting_ = true;
  removeUnlistedEntry();
  selecting_ = false;
  loadIntoForm(
      *p, path,
      (bundled ? tr("Bundled profile (read-only): %1") : tr("Your profile: %1")).arg(path));
}

void ProfilePanel::setProfile(const Profile& profile, const QString& path, const QString& origin) {
  selecting_ = true;
  removeUnlistedEntry();
  int i = path.isEmpty() ? -1 : list_->findData(path);
  QString shown_path = path;
  if (i < 0) {
    // A session names a profile (or carries a copy of one): when it is exactly a listed file,
    // the drop-down shows that file; otherwise an entry of its own says where it came from.
    const std::string json = profileToJson(profile);
    for (int k = 0; k < list_->count() && i < 0; ++k) {
      Problems ignored;
      const QString listed = list_->itemData(k).toString();
      if (const auto p = loadProfile(listed.toStdString(), ignored);
          p && profileToJson(*p) == json) {
        i = k;
        shown_path = listed;
      }
    }
  }
  if (i < 0) {
    list_->insertItem(0,
                      (path.isEmpty() ? tr("%1  (from session)") : tr("%1  (file)"))
                          .arg(QString::fromStdString(profile.name)),
                      QString());
    list_->setItemData(0, path.isEmpty() ? origin : path, Qt::ToolTipRole);
    i = 0;
  }
  list_->setCurrentIndex(i);
  selecting_ = false;
  loadIntoForm(profile, shown_path, origin);
}

void ProfilePanel::removeUnlistedEntry() {
  // Only the entry setProfile() adds has no path: listed files always have one.
  const int i = list_->findData(QString());
  if (i >= 0) list_->removeItem(i);
}

void ProfilePanel::loadIntoForm(const Profile& profile, const QString& path,
                                const QString& origin) {
  loaded_ = profile;
  path_ = path;
  origin_->setText(origin);
  description_->setText(QString::fromStdString(profile.description));
  description_->setVisible(!profile.description.empty());
  form_->setValues(profile);
  form_->setResetValues(profile);
  modified_ = false;
  showModeFields();
  updateDerived();
  updateButtons();
  emit changed();
}

Profile ProfilePanel::profile() const {
  Profile p = loaded_;
  form_->read(p);
  return p;
}

ProfilePanel::State ProfilePanel::state() const {
  return {loaded_, profile(), path_, origin_->text(), modified_};
}

void ProfilePanel::restoreState(const State& state) {
  selecting_ = true;
  removeUnlistedEntry();
  int i = state.path.isEmpty() ? -1 : list_->findData(state.path);
  if (i < 0) {
    list_->insertItem(0, tr("%1  (from session)").arg(QString::fromStdString(state.loaded.name)),
                      QString());
    i = 0;
  }
  list_->setCurrentIndex(i);
  selecting_ = false;
  loaded_ = state.loaded;
  path_ = state.path;
  origin_->setText(state.origin);
  description_->setText(QString::fromStdString(state.loaded.description));
  description_->setVisible(!state.loaded.description.empty());
  form_->setResetValues(state.loaded);
  form_->setValues(state.shown);
  modified_ = state.modified;
  showModeFields();
  updateDerived();
  updateButtons();
  emit changed();
}

QStringList ProfilePanel::problems() const {
  Profile p = loaded_;
  return form_->read(p);
}

void ProfilePanel::setExternalProblems(const FieldProblems& problems) {
  form_->setExternalProblems(problems);
}

QString ProfilePanel::shownEntry() const {
  return list_->currentText();
}

bool ProfilePanel::isBundled() const {
  return isBundledPath(path_, dirs_);
}

void ProfilePanel::setEditable(bool editable) {
  editable_ = editable;
  form_->setEditable(editable);
  list_->setEnabled(editable);
  updateButtons();
  emit editableChanged(editable);
}

void ProfilePanel::onEdited() {
  modified_ = true;
  showModeFields();
  updateDerived();
  updateButtons();
  emit changed();
}

void ProfilePanel::showModeFields() {
  form_->showOnlyMode("human_torque.", form_->text("human_torque.mode"));
}

void ProfilePanel::updateDerived() {
  const Profile p = profile();
  const PlantParameters d = derivePlant(p);
  const QString sq = QString::fromUtf8("²");
  // Computed from the form as it is: say so when that input is invalid (issue 8 item 9).
  const bool stale = !problems().isEmpty() || !checkConsistency(p).empty();
  derived_->setProperty("stale", stale);
  derived_->style()->unpolish(derived_);
  derived_->style()->polish(derived_);
  derived_->setText((stale ? tr("<b>Derived plant — not valid:</b> computed from the fields "
                                "marked ⚠; a run cannot use these values until they are fixed.")
                           : tr("<b>Derived plant</b>")) +
                    tr("<br>"
                       "J = %1 kg·m%2 &nbsp; B = %3 N·m·s/rad &nbsp; A = %4 N·m<br>"
                       "τg = %5 N·m &nbsp; M = J/km = %6 A·s%2/rad &nbsp; peak torque %7 N·m")
                        .arg(fmt(d.inertia_kgm2), sq, fmt(d.viscous_Nms_per_rad), fmt(d.coulomb_Nm),
                             fmt(d.gravity_Nm), fmt(d.normalised_inertia),
                             fmt(d.km_Nm_per_A * p.drive.i_max_A)));
  // Empty optional fields show the estimate they stand for.
  form_->setPlaceholder("patient.shank_mass_kg", tr("auto: %1").arg(fmt(d.shank_mass_kg)));
  form_->setPlaceholder("patient.shank_length_m", tr("auto: %1").arg(fmt(d.shank_length_m)));
  form_->setPlaceholder("patient.shank_com_ratio", tr("auto: %1").arg(fmt(d.shank_com_ratio)));
  form_->setPlaceholder("patient.shank_inertia_kgm2",
                        tr("auto: %1").arg(fmt(d.shank_inertia_kgm2)));
}

void ProfilePanel::updateButtons() {
  const bool bundled = isBundled();
  const bool valid = problems().isEmpty() && checkConsistency(profile()).empty();
  save_->setEnabled(editable_ && !bundled && !path_.isEmpty() && modified_ && valid);
  save_as_->setEnabled(editable_ && valid);
  duplicate_->setEnabled(editable_ && valid);
  revert_->setEnabled(editable_ && modified_);
  if (!editable_) {
    locked_->setText(
        tr("A run is active: stop it to edit the patient. Changes apply at the next Start."));
  } else if (!valid) {
    locked_->setText(tr("Fix the fields marked ⚠ to save or run this profile."));
  } else if (bundled) {
    locked_->setText(
        tr("Bundled profiles are read-only: edits are used for runs; Save as or Duplicate keeps "
           "them."));
  } else {
    locked_->clear();
  }
  locked_->setVisible(!locked_->text().isEmpty());
  save_->setToolTip(bundled ? tr("Bundled profiles are read-only: use Save as or Duplicate")
                            : tr("Write the changes to this user profile (atomically)"));
}

QString ProfilePanel::save() {
  if (path_.isEmpty()) return tr("This profile is not a file yet: use Save as");
  QString error;
  const Profile p = profile();
  if (!saveProfile(path_, p, dirs_, &error)) return error;
  loadIntoForm(p, path_, tr("Your profile: %1").arg(path_));
  return {};
}

QString ProfilePanel::saveAs(const QString& name) {
  Profile p = profile();
  p.name = name.toStdString();
  const QString path = uniqueUserProfilePath(dirs_, name);
  QString error;
  if (!saveProfile(path, p, dirs_, &error)) return error;
  modified_ = false;  // the edits are now in the new file
  reloadList(path);
  return {};
}

QString ProfilePanel::duplicate() {
  return saveAs(tr("%1 (copy)").arg(QString::fromStdString(profile().name)));
}

}  // namespace kjosim::ui
