// Keyboard rules every widget of the application keeps, wherever it is made (windows, dialogs,
// pages built later): installed once on the QApplication, they apply as each widget is polished.
//  - A table leaves Tab to the window: arrows move between its cells, Tab and Shift+Tab move to
//    the next and previous control. (QTableView's default moves Tab from cell to cell and wraps
//    from the last to the first, so a keyboard user could never leave a table: a trap.)
// UI thread.
#pragma once

namespace kjosim::ui {

/// Installs the rules on qApp; call once after the QApplication exists (installStyle does).
void installKeyboardRules();

}  // namespace kjosim::ui
