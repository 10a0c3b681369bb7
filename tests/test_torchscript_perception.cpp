// The TorchScript backends (SAM, GroundingDINO) and their torch-free helpers: WordPiece,
// the caption's masks, resize arithmetic. Models are small stand-ins built here in
// TorchScript source (bench/ToyTorchModels), so the pre/post-processing is checked without
// the real weights.
#include "bench/ToyTorchModels.h"
#include "core/common/Error.h"
#include "core/episode/BackendFactory.h"
#include "core/perception/GroundingText.h"
#include "core/perception/ModelInputs.h"
#include "core/perception/TorchScriptPerception.h"
#include "core/perception/WordPiece.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace adarpg;

namespace {

// A tiny BERT-style vocabulary; the line number is the id.
const std::vector<std::string> kVocab = {"[PAD]", "[UNK]",  "[CLS]", "[SEP]",  ".",     ",",   "?",
                                         "the",   "upper",  "lid",   "handle", "##s",   "red", "un",
                                         "##aff", "##able", "pot",   "body",   "fixed", "on"};
enum Id : std::int64_t { PAD, UNK, CLS, SEP, DOT, COMMA, QMARK, THE, UPPER, LID, HANDLE, S, RED, UN, AFF, ABLE, POT };

std::string writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& bytes) {
  QFile f(dir.filePath(name));
  if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(f.fileName()));
  f.write(bytes);
  return f.fileName().toStdString();
}

std::string writeVocab(const QTemporaryDir& dir, const std::vector<std::string>& vocab,
                       const QString& name = "vocab.txt") {
  QByteArray text;
  for (const auto& t : vocab) text += QByteArray::fromStdString(t) + "\n";
  return writeFile(dir, name, text);
}

/// A frame whose pixels are white where `bright(u, v)` holds and `dark` grey elsewhere.
template <class F>
Frame frameOf(int w, int h, F bright, std::uint8_t dark = 100) {
  Frame f;
  f.width = w, f.height = h;
  f.rgb.resize(std::size_t(w) * h * 3);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      for (int c = 0; c < 3; ++c) f.rgb[(std::size_t(v) * w + u) * 3 + c] = bright(u, v) ? 255 : dark;
  return f;
}

/// Pixels where the mask and "centre inside `b`" differ.
std::size_t mismatches(const Mask& m, const Box& b, bool (*also)(int, int) = nullptr) {
  std::size_t bad = 0;
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u) {
      bool in = u + 0.5 >= b.x0 && u + 0.5 < b.x1 && v + 0.5 >= b.y0 && v + 0.5 < b.y1;
      if (also) in = in && also(u, v);
      bad += (m.data[std::size_t(v) * m.width + u] != 0) != in;
    }
  return bad;
}

QString errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

} // namespace

class TestTorchScriptPerception : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  std::string vocab_, encoder_, decoder_;

private Q_SLOTS:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    vocab_ = writeVocab(dir_, kVocab);
    encoder_ = dir_.filePath("sam_encoder.pt").toStdString();
    decoder_ = dir_.filePath("sam_decoder.pt").toStdString();
    toy::saveSamEncoder(encoder_);
    toy::saveSamDecoder(decoder_);
  }

  // --- WordPiece ---------------------------------------------------------------------------
  void basicTokenisationLowersStripsAccentsAndSplitsPunctuation() {
    using V = std::vector<std::string>;
    QCOMPARE(WordPieceTokenizer::basicTokens("  The Upper\tLID, handle?"),
             (V{"the", "upper", "lid", ",", "handle", "?"}));
    QCOMPARE(WordPieceTokenizer::basicTokens("Lïd CAFÉ"), (V{"lid", "cafe"}));
    QCOMPARE(WordPieceTokenizer::basicTokens("lid\xE7\x9B\x96handle"),
             (V{"lid", "\xE7\x9B\x96", "handle"})); // CJK alone
    QCOMPARE(WordPieceTokenizer::basicTokens("don't $5"), (V{"don", "'", "t", "$", "5"}));
  }

  void wordPieceIsGreedyLongestMatchFirstWithContinuations() {
    const WordPieceTokenizer tok = WordPieceTokenizer::fromFile(vocab_);
    using V = std::vector<std::string>;
    QCOMPARE(tok.tokenize("The upper LID handles."), (V{"the", "upper", "lid", "handle", "##s", "."}));
    QCOMPARE(tok.tokenize("unaffable"), (V{"un", "##aff", "##able"}));
    QCOMPARE(tok.tokenize("unaffablex pot"), (V{"[UNK]", "pot"})); // no "##x": the whole word is unknown
    QCOMPARE(tok.tokenize("kettle"), (V{"[UNK]"}));
    QCOMPARE(tok.tokenize(std::string(101, 'a')), (V{"[UNK]"}));
    QCOMPARE(tok.encode("Red lid"), (std::vector<std::int64_t>{CLS, RED, LID, SEP}));
  }

  void badVocabulariesAreErrorsNamingTheFile() {
    QVERIFY(errorOf([] { WordPieceTokenizer::fromFile("/nonexistent/vocab.txt"); }).contains("/nonexistent/vocab.txt"));
    const std::string noCls = writeVocab(dir_, {"[PAD]", "[UNK]", "[SEP]", "lid"}, "nocls.txt");
    const QString e1 = errorOf([&] { WordPieceTokenizer::fromFile(noCls); });
    QVERIFY2(e1.contains("nocls.txt") && e1.contains("[CLS]"), qPrintable(e1));
    const std::string twice = writeVocab(dir_, {"[PAD]", "[UNK]", "[CLS]", "[SEP]", "lid", "lid"}, "twice.txt");
    const QString e2 = errorOf([&] { WordPieceTokenizer::fromFile(twice); });
    QVERIFY2(e2.contains("twice.txt") && e2.contains("'lid' twice"), qPrintable(e2));
    QVERIFY(errorOf([&] { WordPieceTokenizer::fromFile(writeFile(dir_, "empty.txt", "")); }).contains("empty.txt"));
  }

  // --- The caption's masks ------------------------------------------------------------------
  void captionIsLowerCasedAndEndedWithADot() {
    QCOMPARE(groundingCaption("  The Upper Lid "), std::string("the upper lid ."));
    QCOMPARE(groundingCaption("lid."), std::string("lid."));
    QCOMPARE(groundingCaption(""), std::string(" ."));
  }

  void positionIdsRestartAndAttentionStaysWithinAPhrase() {
    const WordPieceTokenizer tok = WordPieceTokenizer::fromFile(vocab_);
    const GroundingTextInputs in = groundingTextInputs(tok, groundingCaption("The upper lid. Fixed handle"));
    // [CLS] the upper lid . fixed handle . [SEP]
    QCOMPARE(in.inputIds, (std::vector<std::int64_t>{CLS, THE, UPPER, LID, DOT, 18, HANDLE, DOT, SEP}));
    QCOMPARE(in.positionIds, (std::vector<std::int64_t>{0, 0, 1, 2, 3, 0, 1, 2, 0}));
    QCOMPARE(in.tokenMask, std::vector<std::uint8_t>(9, 1));
    const std::size_t n = 9;
    auto att = [&](std::size_t r, std::size_t c) { return in.selfAttention[r * n + c] != 0; };
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t c = 0; c < n; ++c) {
        const bool phrase1 = r >= 1 && r <= 4 && c >= 1 && c <= 4;
        const bool phrase2 = r >= 5 && r <= 7 && c >= 5 && c <= 7;
        QVERIFY2(att(r, c) == (r == c || phrase1 || phrase2), qPrintable(QString("row %1 col %2").arg(r).arg(c)));
      }
  }

  void longCaptionsAreCutTo256Tokens() {
    const WordPieceTokenizer tok = WordPieceTokenizer::fromFile(vocab_);
    std::string text;
    for (int i = 0; i < 150; ++i) text += "red lid . ";
    const GroundingTextInputs in = groundingTextInputs(tok, groundingCaption(text));
    QCOMPARE(int(in.size()), kGroundingMaxTokens);
    QCOMPARE(int(in.selfAttention.size()), kGroundingMaxTokens * kGroundingMaxTokens);
    QCOMPARE(in.inputIds[255], std::int64_t(DOT)); // "red lid ." x 85 after [CLS]: the 85th "."
    QCOMPARE(in.positionIds[255], std::int64_t(2));
  }

  void phrasesJoinTheTokensAboveTheTextThreshold() {
    const WordPieceTokenizer tok = WordPieceTokenizer::fromFile(vocab_);
    const GroundingTextInputs in = groundingTextInputs(tok, groundingCaption("the upper lid, handles"));
    // [CLS] the upper lid , handle ##s . [SEP]
    QCOMPARE(groundingPhrase(tok, in, {0.9f, 0.1f, 0.5f, 0.6f, 0.2f, 0.1f, 0.1f, 0.9f, 0.9f}, 0.25),
             std::string("upper lid"));
    QCOMPARE(groundingPhrase(tok, in, {0, 0, 0, 0.3f, 0.3f, 0.7f, 0.7f, 0, 0}, 0.25), std::string("lid, handles"));
    QCOMPARE(groundingPhrase(tok, in, std::vector<float>(9, 0.2f), 0.25), std::string());
  }

  // --- Resize arithmetic --------------------------------------------------------------------
  void resizeArithmeticMatchesTheOfficialTransforms() {
    auto size = [](const ResizedSize& r) { return QSize(r.width, r.height); };
    QCOMPARE(size(samResize(640, 480)), QSize(1024, 768));
    QCOMPARE(size(samResize(480, 640)), QSize(768, 1024));
    QCOMPARE(size(samResize(333, 250)), QSize(1024, 769));           // 250 * 1024 / 333 = 768.77, rounded
    QCOMPARE(size(groundingDinoResize(640, 480)), QSize(1066, 800)); // int(800 * 640 / 480)
    QCOMPARE(size(groundingDinoResize(480, 640)), QSize(800, 1066));
    QCOMPARE(size(groundingDinoResize(2000, 500)), QSize(1332, 333)); // long side capped at 1333
    QCOMPARE(size(groundingDinoResize(1066, 800)), QSize(1066, 800));
    const Box b = boxFromNormalisedCxcywh(0.5, 0.5, 0.5, 0.5, 640, 480);
    QCOMPARE(QRectF(b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0), QRectF(160, 120, 320, 240));
    const Box c = boxFromNormalisedCxcywh(0.95, 0.05, 0.2, 0.2, 640, 480); // clipped to the image
    QCOMPARE(QRectF(c.x0, c.y0, c.x1 - c.x0, c.y1 - c.y0), QRectF(544, 0, 96, 72));
  }

  // --- SAM ----------------------------------------------------------------------------------
  void samMaskCoversThePromptedBoxInTheOriginalFrame() {
    SamSegmenter sam({encoder_, decoder_, 2});
    for (const QSize size : {QSize(640, 480), QSize(480, 640), QSize(333, 250)}) {
      const Frame f = frameOf(size.width(), size.height(), [](int, int) { return true; });
      Box box;
      box.x0 = 0.31 * size.width(), box.y0 = 0.2371 * size.height(), box.x1 = 0.77 * size.width(),
      box.y1 = 0.6127 * size.height();
      const Mask m = sam.segment(f, box);
      QCOMPARE(m.width, size.width());
      QCOMPARE(m.height, size.height());
      QVERIFY2(m.count() > 0, qPrintable(QString("empty mask at %1x%2").arg(size.width()).arg(size.height())));
      QCOMPARE(mismatches(m, box), std::size_t(0)); // the box mask (IoU 0.9), not the whole image (0.2)
      QVERIFY(std::abs(m.score - 0.9) < 1e-6);
    }
  }

  void samInputIsNormalisedOn0To255AndPaddedBottomRight() {
    SamSegmenter sam({encoder_, decoder_, 2});
    Box all;
    all.x1 = 640, all.y1 = 480;
    // All white: every pixel is bright in the encoder's input only if the image sits at the
    // top left of the padded square (the padding is 0 after normalisation, so not bright).
    const Mask white = sam.segment(frameOf(640, 480, [](int, int) { return true; }), all);
    QCOMPARE(white.count(), std::size_t(640 * 480));
    // Left half white, right half black: 255 is bright after (x - 123.675) / 58.395, 0 is not.
    const Mask half = sam.segment(frameOf(
                                      640, 480, [](int u, int) { return u < 320; }, 0),
                                  all);
    QCOMPARE(mismatches(half, all, [](int u, int) { return u < 320; }), std::size_t(0));
    // Grey 100 is dark on 0-255 values (it would be bright on 0-1 values).
    QCOMPARE(sam.segment(frameOf(640, 480, [](int, int) { return false; }), all).count(), std::size_t(0));
  }

  void samReusesTheEmbeddingOfTheSameFrame() {
    SamSegmenter sam({encoder_, decoder_, 2});
    const Frame f = frameOf(640, 480, [](int u, int v) { return u > v; });
    Box a;
    a.x0 = 10, a.y0 = 10, a.x1 = 200, a.y1 = 200;
    Box b = a;
    b.x1 = 400;
    sam.segment(f, a);
    QVERIFY(!sam.lastTimes().cached);
    const Mask mb = sam.segment(f, b);
    QVERIFY(sam.lastTimes().cached);
    QVERIFY(mb.count() > 0);
    sam.segment(frameOf(640, 480, [](int u, int) { return u > 5; }), b);
    QVERIFY(!sam.lastTimes().cached);
    QVERIFY(sam.name().rfind("torchscript-sam:sam_encoder.pt", 0) == 0);
  }

  void samModelErrorsNameTheFileOrTheShape() {
    const QString missing = errorOf([&] { SamSegmenter({"/nonexistent/enc.pt", decoder_, 0}); });
    QVERIFY2(missing.contains("/nonexistent/enc.pt") && missing.contains("SAM image encoder"), qPrintable(missing));
    const std::string junk = writeFile(dir_, "junk.pt", "this is not a TorchScript archive");
    const QString malformed = errorOf([&] { SamSegmenter({encoder_, junk, 0}); });
    QVERIFY2(malformed.contains(QString::fromStdString(junk)) && malformed.contains("not a loadable TorchScript"),
             qPrintable(malformed));
    QVERIFY(errorOf([&] { SamSegmenter({"", decoder_, 0}); }).contains("--sam-encoder"));

    const std::string smallGrid = dir_.filePath("enc32.pt").toStdString();
    toy::saveSamEncoder(smallGrid, 32);
    SamSegmenter wrongEncoder({smallGrid, decoder_, 0});
    const Frame f = frameOf(640, 480, [](int, int) { return true; });
    Box b;
    b.x1 = 100, b.y1 = 100;
    const QString e1 = errorOf([&] { wrongEncoder.segment(f, b); });
    QVERIFY2(e1.contains("1x256x32x32") && e1.contains("expected 1x256x64x64") && e1.contains("enc32.pt"),
             qPrintable(e1));

    const std::string halfHeight = dir_.filePath("dec_half.pt").toStdString();
    toy::saveSamDecoder(halfHeight, 2);
    SamSegmenter wrongDecoder({encoder_, halfHeight, 0});
    const QString e2 = errorOf([&] { wrongDecoder.segment(f, b); });
    QVERIFY2(e2.contains("1x3x240x640") && e2.contains("expected 1xKx480x640"), qPrintable(e2));
  }

  // --- GroundingDINO ------------------------------------------------------------------------
  void groundingKeepsQueriesAboveTheBoxThresholdWithTheirPhrases() {
    const std::string model = saveDino("dino.pt");
    GroundingDinoGrounder dino({model, vocab_});
    // Left quarter white: query 0's box is the bright region, found in the resized, normalised image.
    const Frame f = frameOf(640, 480, [](int u, int) { return u < 160; });
    const std::vector<Box> boxes = dino.ground(f, "The upper lid handle");
    QCOMPARE(int(boxes.size()), 2);
    QCOMPARE(boxes[0].phrase, std::string("upper lid")); // "the" at 0.18 is under the text threshold
    QVERIFY(std::abs(boxes[0].score - 1 / (1 + std::exp(-2.0))) < 1e-5);
    QVERIFY2(std::abs(boxes[0].x0) < 1e-6 && std::abs(boxes[0].x1 - 160) < 1.5 && std::abs(boxes[0].y0) < 1e-6 &&
                 std::abs(boxes[0].y1 - 480) < 1e-3,
             qPrintable(QString("%1 %2 %3 %4").arg(boxes[0].x0).arg(boxes[0].y0).arg(boxes[0].x1).arg(boxes[0].y1)));
    QCOMPARE(boxes[1].phrase, std::string("handle"));
    // cxcywh (0.75, 0.5, 0.2, 0.4) of 640x480 (float32 outputs: within 1e-3 px)
    QVERIFY(std::abs(boxes[1].x0 - 416) < 1e-3 && std::abs(boxes[1].y0 - 144) < 1e-3 &&
            std::abs(boxes[1].x1 - 544) < 1e-3 && std::abs(boxes[1].y1 - 336) < 1e-3);
    QVERIFY(dino.name().rfind("torchscript-groundingdino:dino.pt", 0) == 0);

    // Lower thresholds keep query 2 (0.31) and put "the" into query 0's phrase.
    GroundingDinoConfig low{model, vocab_};
    low.boxThreshold = 0.3;
    low.textThreshold = 0.15;
    const std::vector<Box> more = GroundingDinoGrounder(low).ground(f, "the upper lid handle");
    QCOMPARE(int(more.size()), 3);
    QCOMPARE(more[0].phrase, std::string("the upper lid"));
    // Word pieces are glued back together.
    QCOMPARE(dino.ground(f, "handles")[0].phrase, std::string("handles"));
  }

  void groundingReadsDictOutputsAndChecksShapes() {
    GroundingDinoGrounder dict({saveDino("dino_dict.pt", true), vocab_});
    const Frame f = frameOf(640, 480, [](int u, int) { return u < 160; });
    QCOMPARE(int(dict.ground(f, "the upper lid handle").size()), 2);
    GroundingDinoGrounder narrow({saveDino("dino_128.pt", false, 128), vocab_});
    const QString e = errorOf([&] { narrow.ground(f, "lid"); });
    QVERIFY2(e.contains("1x900x128") && e.contains("expected 1x900x256") && e.contains("dino_128.pt"), qPrintable(e));
    QVERIFY(errorOf([&] { GroundingDinoGrounder({"/nonexistent/dino.pt", vocab_}); }).contains("/nonexistent/dino.pt"));
    QVERIFY(errorOf([&] {
              GroundingDinoGrounder({saveDino("d2.pt"), "/nonexistent/vocab.txt"});
            }).contains("/nonexistent/vocab.txt"));
  }

  // --- Backend factory -----------------------------------------------------------------------
  void theFactoryMakesTheTorchScriptBackendsFromPaths() {
    BackendChoice c;
    c.grounder = "torchscript";
    c.torchscript.samEncoder = encoder_;
    c.torchscript.samDecoder = decoder_;
    c.torchscript.groundingDino = saveDino("dino_factory.pt");
    c.torchscript.bertVocab = vocab_;
    const PerceptionBackends p = makePerception(c);
    QVERIFY(p.grounder->name().rfind("torchscript-groundingdino:", 0) == 0);
    QVERIFY(p.segmenter->name().rfind("torchscript-sam:", 0) == 0);
    c.torchscript.samDecoder = "/nonexistent/decoder.pt";
    const QString e = errorOf([&] { makePerception(c); });
    QVERIFY2(e.contains("torchscript") && e.contains("/nonexistent/decoder.pt"), qPrintable(e));
  }

private:
  std::string saveDino(const QString& name, bool dict = false, int columns = 256) {
    const std::string path = dir_.filePath(name).toStdString();
    std::vector<toy::DinoQuery> q(6);
    q[0] = {0, {{LID, 2.0f}, {UPPER, 0.0f}, {THE, -1.5f}}};
    q[1] = {1, {{HANDLE, 0.5f}, {S, 0.5f}}, 0.75f, 0.5f, 0.2f, 0.4f};
    q[2] = {2, {{HANDLE, -0.8f}}, 0.3f, 0.3f, 0.1f, 0.1f};
    q[3] = {3, {{POT, 5.0f}}, 0.3f, 0.3f, 0.1f, 0.1f}; // "pot" is not in the caption
    q[4] = {4, {{LID, 3.0f}}, 1.5f, 0.5f, 0.2f, 0.2f}; // wholly outside the image
    q[5] = {5, {{RED, 3.0f}}, 0.2f, 0.2f, 0.1f, 0.1f};
    toy::saveGroundingDino(path, int(kVocab.size()), q, dict, columns);
    return path;
  }
};

QTEST_GUILESS_MAIN(TestTorchScriptPerception)
#include "test_torchscript_perception.moc"
