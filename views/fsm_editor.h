#pragma once
/// The PFSM graph editor of the studio: palette and inspector | canvas, the FSM string and the
/// problems list below, and a message line for refused edits. Owns the FsmDocument; a main window
/// embeds it, adds its actions to menus and listens to designChanged.
#include <QString>
#include <QStringList>
#include <QWidget>

class QAction;
class QLabel;

namespace automode::views {

class FsmCanvas;
class FsmDocument;
class FsmInspector;
class FsmPalette;
class FsmProblems;
class FsmTextPane;

class FsmEditor : public QWidget {
  Q_OBJECT

 public:
  explicit FsmEditor(QWidget* parent = nullptr);

  FsmDocument* document() const { return document_; }
  FsmCanvas* canvas() const { return canvas_; }
  FsmPalette* palette() const { return palette_; }
  FsmInspector* inspector() const { return inspector_; }
  FsmTextPane* textPane() const { return text_; }
  FsmProblems* problems() const { return problems_; }

  /// the document's canonical string (empty while it has no state)
  QString canonical() const;
  /// the message line: the last refused edit or failed file operation, empty after a change
  QString message() const;
  /// the file last opened or saved, empty for a new design
  QString currentFile() const { return current_file_; }
  /// true when the document differs from the file last opened or saved
  bool isModified() const;

  /// Ctrl+Z, Ctrl+Shift+Z, Delete/Backspace (on the canvas), Ctrl+Shift+L; widget-with-children
  /// shortcuts of the editor, so a main window can also put them in its menus
  QAction* undoAction() const { return undo_; }
  QAction* redoAction() const { return redo_; }
  QAction* deleteAction() const { return delete_; }
  QAction* autoLayoutAction() const { return layout_; }
  /// on the canvas (the text pane keeps its own): Ctrl+C, Ctrl+V, Ctrl+D, Ctrl+A
  QAction* copyAction() const { return copy_; }
  QAction* pasteAction() const { return paste_; }
  QAction* duplicateAction() const { return duplicate_; }
  QAction* selectAllAction() const { return select_all_; }
  /// the graph's view, anywhere in the editor: Ctrl++ (and Ctrl+=), Ctrl+-, Ctrl+0
  QAction* zoomInAction() const { return zoom_in_; }
  QAction* zoomOutAction() const { return zoom_out_; }
  QAction* fitAction() const { return fit_; }

  /// reads a .fsm file or a plain FSM string file (views/fsm_file.h); clears the undo history
  bool openFile(const QString& path, QString* error = nullptr);
  /// an empty design with no file (File → New); clears the undo history
  void newDesign();
  /// writes a .fsm file atomically
  bool saveFile(const QString& path, QString* error = nullptr);
  /// a pasted AutoMoDe or paper-dialect string replaces the FSM (one undo step, laid out anew)
  bool importString(const QString& text, QString* error = nullptr);
  /// the graph as drawn (without the selection) as SVG / PNG (2 pixels per scene unit)
  bool exportSvg(const QString& path, QString* error = nullptr);
  bool exportPng(const QString& path, QString* error = nullptr);
  /// the graph as drawn as a standalone LaTeX/TikZ picture (views/fsm_tikz.h), written atomically
  bool exportTikz(const QString& path, QString* error = nullptr);
  /// the .tex text exportTikz writes
  QString tikz() const;

  /// files opened or saved, most recent first, at most kMaxRecentFiles, kept in
  /// QSettings("AutoMoDe", "Studio") under "recentFiles"
  QStringList recentFiles() const;
  static constexpr int kMaxRecentFiles = 8;

 signals:
  /// after every change of the document, with its canonical string
  void designChanged(const QString& canonical);
  void recentFilesChanged(const QStringList& files);
  void currentFileChanged(const QString& path);

 private:
  void addRecentFile(const QString& path);
  void setCurrentFile(const QString& path);
  void showMessage(const QString& message);
  bool fail(const QString& message, QString* error);

  FsmDocument* document_;
  FsmPalette* palette_;
  FsmCanvas* canvas_;
  FsmInspector* inspector_;
  FsmTextPane* text_;
  FsmProblems* problems_;
  QLabel* message_;
  QAction* undo_;
  QAction* redo_;
  QAction* delete_;
  QAction* layout_;
  QAction* copy_;
  QAction* paste_;
  QAction* duplicate_;
  QAction* select_all_;
  QAction* zoom_in_;
  QAction* zoom_out_;
  QAction* fit_;
  QString current_file_;
};

}  // namespace automode::views
