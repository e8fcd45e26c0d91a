// The clinic report of a protocol run (ui/report/report_protocol.cpp): the session section is
// there, its heading kept on the page of the timeline and the verdict table (one row per block with
// its figures) and each block's charts; the report of a plain exercise has none of it.
#include <catch2/catch.hpp>

#include <QFile>
#include <QTemporaryDir>

#include "protocol_support.h"
#include "report_test_support.h"
#include "ui/report/report.h"
#include "ui/widgets/language.h"

using namespace kjosim;
using namespace kjosim::ui;
using kjosim::ui::test::inputsFor;
using kjosim::ui::test::pdfWords;
using kjosim::ui::test::protocolScenario;

TEST_CASE("a protocol run's report has the session, its blocks and their charts",
          "[report_protocol]") {
  QTemporaryDir dir;
  const Scenario sc = protocolScenario(2, 2, 1, 5.0);
  const QString pdf = dir.path() + "/protocol.pdf";
  QString error;
  REQUIRE(writeReport(inputsFor(sc, "protocol.json"), pdf, &error));
  if (const QByteArray keep = qgetenv("KJOSIM_KEEP_REPORT"); !keep.isEmpty())
    QFile::copy(pdf, QString::fromLocal8Bit(keep));  // to look at its pages
  const QString words = pdfWords(pdf);
  CHECK(words.contains("The session, block by block"));
  CHECK(words.contains("Test session: 2 blocks"));
  CHECK(words.contains("Peak current"));
  CHECK(words.contains("Block 1 · Block 1"));
  CHECK(words.contains("Block 2 · Block 2"));
  // To rerun a protocol run the report gives the protocol, not a one-exercise session.
  CHECK(words.contains("Appendix: the protocol file"));
  CHECK(words.contains("kjosim-cli run --protocol FILE.json"));

  // The heading is on the page of the timeline's words and of the table (kept together).
  const int pages = kjosim::ui::test::poppler("pdfinfo", {pdf})
                        .section("Pages:", 1)
                        .simplified()
                        .section(' ', 0, 0)
                        .toInt();
  int session_page = 0;
  for (int p = 1; p <= pages && session_page == 0; ++p) {
    if (pdfWords(pdf, p).contains("The session, block by block")) session_page = p;
  }
  REQUIRE(session_page > 0);
  const QString page_words = pdfWords(pdf, session_page);
  CHECK(page_words.contains("Test session: 2 blocks"));
  CHECK(page_words.contains("RMS error"));

  const Scenario plain = kjosim::ui::test::defaultScenario();
  const QString plain_pdf = dir.path() + "/plain.pdf";
  REQUIRE(writeReport(inputsFor(plain, "plain.json"), plain_pdf, &error));
  CHECK_FALSE(pdfWords(plain_pdf).contains("The session, block by block"));
}

TEST_CASE("a protocol run's report in German", "[report_protocol]") {
  QTemporaryDir dir;
  const Scenario sc = protocolScenario(2, 2, 1, 5.0);
  const QString pdf = dir.path() + "/protocol-de.pdf";
  QString error;
  bool written = false;
  {
    const test::LanguageScope german("de");  // English again at the scope's end, also on failure
    written = writeReport(inputsFor(sc, "protocol.json"), pdf, &error);
  }
  REQUIRE(written);
  if (const QByteArray keep = qgetenv("KJOSIM_KEEP_REPORT_DE"); !keep.isEmpty())
    QFile::copy(pdf, QString::fromLocal8Bit(keep));
  const QString words = pdfWords(pdf);
  CHECK(words.contains("Die Sitzung, Block für Block"));
  CHECK(words.contains("Test session: 2 Blöcke"));
  CHECK(words.contains("Laufzeit"));
  CHECK(words.contains("Max. Strom [A]"));
  CHECK(words.contains("Anhang: die Protokolldatei"));
  CHECK_FALSE(words.contains("The session, block by block"));
}
