#include "scenario/yaml_document.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <sstream>
#include <string_view>
#include <vector>

#include "tava/core/error.hpp"

namespace tava {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// How deep the text nests and the 1-based line where it is deepest.
struct NestingEstimate {
  int depth = 0;
  int line = 0;
};

// A line-by-line scan that follows only what changes nesting: indentation, block indicators,
// flow brackets, and quotes and comments (whose brackets do not count).
class NestingScanner {
 public:
  NestingEstimate scan(std::string_view text) {
    std::size_t start = 0;
    int line = 1;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) {
        end = text.size();
      }
      scan_line(text.substr(start, end - start), line);
      start = end + 1;
      ++line;
    }
    return deepest_;
  }

 private:
  void scan_line(std::string_view line, int line_number) {
    std::size_t at = 0;
    if (quote_ == 0 && flow_depth_ == 0) {
      at = scan_block_start(line);
      note_depth(line_number);
    }
    char previous = ' ';
    for (; at < line.size(); ++at) {
      const char c = line[at];
      if (quote_ != 0) {
        const bool doubled_single =
            quote_ == '\'' && c == '\'' && at + 1 < line.size() && line[at + 1] == '\'';
        if ((quote_ == '"' && c == '\\') || doubled_single) {
          ++at;  // an escaped quote ("\"" or '') never closes the string
        } else if (c == quote_) {
          quote_ = 0;
        }
        previous = c;
        continue;
      }
      if (c == '#' && is_blank(previous)) {
        return;  // the rest is a comment
      }
      // A quote opens a scalar only where a node may start: after a blank or a flow indicator.
      const bool at_node_start =
          is_blank(previous) || std::string_view("[{,:").find(previous) != std::string_view::npos;
      if ((c == '\'' || c == '"') && at_node_start) {
        quote_ = c;
      } else if (c == '[' || c == '{') {
        ++flow_depth_;
        note_depth(line_number);
      } else if ((c == ']' || c == '}') && flow_depth_ > 0) {
        --flow_depth_;
      }
      previous = c;
    }
  }

  // Updates the open block levels from the line's indentation and leading "- " or "? "
  // indicators (each of which opens one more level, as in "- - item"); returns where the
  // line's content starts.
  std::size_t scan_block_start(std::string_view line) {
    std::size_t at = 0;
    while (at < line.size() && line[at] == ' ') {
      ++at;
    }
    if (at == line.size() || is_blank(line[at]) || line[at] == '#') {
      return at;  // blank or comment lines open nothing
    }
    const int indent = static_cast<int>(at);
    while (!indents_.empty() && indents_.back() >= indent) {
      indents_.pop_back();
    }
    indents_.push_back(indent);
    indicators_ = 0;
    while (at < line.size() && (line[at] == '-' || line[at] == '?') &&
           (at + 1 == line.size() || is_blank(line[at + 1]))) {
      ++indicators_;
      ++at;
      while (at < line.size() && is_blank(line[at])) {
        ++at;
      }
    }
    return at;
  }

  void note_depth(int line_number) {
    const int depth = static_cast<int>(indents_.size()) + indicators_ + flow_depth_;
    if (depth > deepest_.depth) {
      deepest_ = {depth, line_number};
    }
  }

  std::vector<int> indents_;  // indentation of each open block level
  int indicators_ = 0;        // block indicators on the last block line
  int flow_depth_ = 0;
  char quote_ = 0;  // the quote character while inside a quoted scalar
  NestingEstimate deepest_;
};

int line_of(const YAML::Mark& mark) { return mark.is_null() ? 0 : mark.line + 1; }

// Parse events are ignored; only where a document starts is kept.
class DocumentStartRecorder : public YAML::EventHandler {
 public:
  YAML::Mark start = YAML::Mark::null_mark();

  void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& /*mark*/, YAML::anchor_t /*anchor*/) override {}
  void OnAlias(const YAML::Mark& /*mark*/, YAML::anchor_t /*anchor*/) override {}
  void OnScalar(const YAML::Mark& /*mark*/, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                const std::string& /*value*/) override {}
  void OnSequenceStart(const YAML::Mark& /*mark*/, const std::string& /*tag*/,
                       YAML::anchor_t /*anchor*/, YAML::EmitterStyle::value /*style*/) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& /*mark*/, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                  YAML::EmitterStyle::value /*style*/) override {}
  void OnMapEnd() override {}
};

// Refuses text with anything after its first document. This parses at most two documents:
// YAML::LoadAll would loop forever on a stray ',' (it keeps reporting empty documents,
// jbeder/yaml-cpp#1040, fixed upstream after 0.7 by PR #1319).
void expect_single_document(const std::string& text, const std::string& source) {
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  DocumentStartRecorder recorder;
  if (!parser.HandleNextDocument(recorder) || !parser.HandleNextDocument(recorder)) {
    return;
  }
  throw InputError(source, line_of(recorder.start),
                   "more YAML follows the scenario here (a second document, or a stray token); "
                   "the file must hold exactly one document");
}

}  // namespace

int estimate_yaml_nesting(const std::string& text) { return NestingScanner().scan(text).depth; }

YAML::Node load_yaml_document(const std::string& text, const std::string& source,
                              const YamlLimits& limits) {
  if (text.size() > limits.max_bytes) {
    throw InputError(source, "the file has " + std::to_string(text.size()) +
                                 " bytes; a YAML input may have at most " +
                                 std::to_string(limits.max_bytes));
  }
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n');
    throw InputError(source, static_cast<int>(line),
                     "the file holds a NUL byte; it is not a YAML text file");
  }
  const NestingEstimate nesting = NestingScanner().scan(text);
  if (nesting.depth > limits.max_nesting) {
    throw InputError(source, nesting.line,
                     "collections nest deeper than " + std::to_string(limits.max_nesting) +
                         " levels; a scenario never needs that");
  }
  try {
    expect_single_document(text, source);
    return YAML::Load(text);  // a null node for empty text
  } catch (const YAML::DeepRecursion& error) {
    // yaml-cpp's own depth limit: a backstop for nesting the estimate above missed.
    throw InputError(source, line_of(error.mark), "collections nest too deeply");
  } catch (const YAML::Exception& error) {
    throw InputError(source, line_of(error.mark), "YAML syntax error: " + error.msg);
  }
}

}  // namespace tava
