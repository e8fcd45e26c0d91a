// A phrase (engine/schema/phrase.h): its English rendering, one argument kind at a time, the
// templates listed by the verdict, the suggestions, the places, the aborts, the Ts bound and the
// tuner (each once, each with as many arguments as it has placeholders), and a phrase found again
// in its English (phraseFromText).
#include "engine/schema/phrase.h"

#include <catch2/catch.hpp>
#include <set>
#include <string>

#include "engine/model/protocol.h"
#include "engine/model/verdict.h"
#include "engine/run/simulator.h"
#include "engine/run/suggestions.h"
#include "engine/tune/tune.h"

using namespace kjosim;

TEST_CASE("a phrase writes its template with its arguments in English", "[phrase]") {
  CHECK(fillTemplate("%2 before %1, %3 kept, 5 % left", {"a", "b"}) ==
        "b before a, %3 kept, 5 % left");
  CHECK(fillTemplate("%1", {"%2", "x"}) == "%2");  // one pass: an argument is not filled again
  CHECK(fillTemplate("%10 and %1", std::vector<std::string>(10, "y")) == "y and y");

  CHECK(Phrase{"at %1", {secondsArg(2.41)}}.english() == "at 2.410 s");
  CHECK(Phrase{"at %1", {secondsArg(12.5)}}.english() == "at 12.50 s");
  CHECK(Phrase{"%1", {numberArg(6.4, NumberStyle::Brief, 2, "\xC2\xB0")}}.english() ==
        "6.4\xC2\xB0");
  CHECK(Phrase{"%1", {numberArg(5.0, NumberStyle::Brief, 2, "A")}}.english() == "5 A");
  CHECK(Phrase{"%1", {numberArg(-0.001, NumberStyle::Brief, 2)}}.english() == "0");
  CHECK(Phrase{"%1", {numberArg(2.0, NumberStyle::Fixed, 2, "A")}}.english() == "2.00 A");
  CHECK(Phrase{"%1", {numberArg(0.01, NumberStyle::Shortest, 0, "rad/s")}}.english() ==
        "0.01 rad/s");
  CHECK(Phrase{"(%1)", {countArg(1, "%n times", "once")}}.english() == "(once)");
  CHECK(Phrase{"(%1)", {countArg(3, "%n times", "once")}}.english() == "(3 times)");
  CHECK(
      Phrase{"%1 and %2", {textArg("CPM"), phraseArg({"after %1", {secondsArg(1.0)}})}}.english() ==
      "CPM and after 1.000 s");
  CHECK(numberDecimals(numberArg(6.4, NumberStyle::Brief, 2)) == 1);
  CHECK(numberDecimals(secondsArg(3.0)) == 3);
}

TEST_CASE("the engine's templates are listed once, each placeholder numbered from 1", "[phrase]") {
  std::set<std::string> seen;
  for (const auto* list :
       {&verdictTemplates(), &suggestionTemplates(), &placeTemplates(), &abortTemplates(),
        &boundTemplates(), &tuneTemplates(), &protocolProblemTemplates()}) {
    for (std::string_view t : *list) {
      INFO(std::string(t));
      CHECK(seen.emplace(t).second);
      // %1 ... %k all there when %k is (a gap would drop an argument without a word).
      int highest = 0;
      for (int k = 1; k <= 12; ++k) {
        if (t.find("%" + std::to_string(k)) != std::string_view::npos) highest = k;
      }
      for (int k = 1; k < highest; ++k)
        CHECK(t.find("%" + std::to_string(k)) != std::string_view::npos);
    }
  }
  CHECK(seen.size() > 40);
}

TEST_CASE("a text written from listed templates gives its phrase back", "[phrase]") {
  const std::vector<std::string_view> templates = {"%1: %2",
                                                   "%1: %2 (worst: %3)",
                                                   "robust",
                                                   "peak current after %1",
                                                   "mass -%1 %",
                                                   "verdict",
                                                   "the %1 check failed %2",
                                                   "on the nominal patient",
                                                   "at most %1 blocks"};
  const std::string name = "robust: peak current after 0.5 s (worst: mass -20 %)";
  const auto p = phraseFromText(name, templates);
  REQUIRE(p);
  CHECK(p->id == "%1: %2 (worst: %3)");  // the template with the most words of its own
  CHECK(p->english() == name);
  REQUIRE(p->args.size() == 3);
  CHECK(p->args[0].kind == PhraseArg::Kind::Nested);
  CHECK(p->args[0].nested->id == "robust");
  REQUIRE(p->args[1].kind == PhraseArg::Kind::Nested);
  const PhraseArg& after = p->args[1].nested->args.at(0);
  CHECK(after.kind == PhraseArg::Kind::Number);  // "0.5 s": a number with its unit
  CHECK(after.value == 0.5);
  CHECK(after.unit == "s");
  CHECK(numberDigits(after) == "0.5");
  CHECK(p->args[2].nested->args.at(0).kind == PhraseArg::Kind::Number);

  // A list of listed texts is a nested list; a text no template fits stays text.
  const std::string list = "robust: verdict, robust: peak current after 1 s";
  const auto l = phraseFromText("the " + list + " check failed on the nominal patient", templates);
  REQUIRE(l);
  CHECK(l->english() == "the " + list + " check failed on the nominal patient");
  REQUIRE(l->args.at(0).kind == PhraseArg::Kind::Nested);
  CHECK(l->args[0].nested->id == "%1, %2");
  CHECK(phraseFromText("at most 12 blocks", templates)->args.at(0).kind == PhraseArg::Kind::Number);
  const auto odd = phraseFromText("at most many blocks", templates);
  REQUIRE(odd);
  CHECK(odd->args.at(0).kind == PhraseArg::Kind::Text);
  CHECK_FALSE(phraseFromText("nothing listed", templates));
  CHECK_FALSE(phraseFromText("", templates));
  // A number kept only when it reads back exactly ("1e+03" and "0.50" are not rewritten).
  CHECK(phraseFromText("at most 1e+03 blocks", templates)->args.at(0).kind ==
        PhraseArg::Kind::Text);
  CHECK(phraseFromText("at most 0.50 blocks", templates)->english() == "at most 0.50 blocks");
}
