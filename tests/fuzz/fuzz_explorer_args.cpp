// Fuzz target: stickslip-explorer's command line through parseExplorerOptions, the function
// main() calls before any QApplication exists. Any input either parses into options or is
// refused with a non-empty message; help and version have their texts.
#include "fuzz_check.h"

#include "explorer_options.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace stickslip;
    if (size > fuzz::kMaxInputBytes) return 0;
    static const bool named = [] {  // as main() does before parsing
        QCoreApplication::setApplicationName(QStringLiteral("stickslip-explorer"));
        QCoreApplication::setOrganizationName(QStringLiteral("stickslip"));
        QCoreApplication::setApplicationVersion(QStringLiteral("0.1.0"));
        return true;
    }();
    (void)named;
    QStringList arguments{QStringLiteral("stickslip-explorer")};
    for (const std::string& a : fuzz::splitArguments(data, size))
        arguments << QString::fromLocal8Bit(a.data(), int(a.size()));
    QString error;
    const std::optional<explorer::ExplorerOptions> options = explorer::parseExplorerOptions(arguments, &error);
    if (!options) {
        STICKSLIP_FUZZ_EXPECT(!error.isEmpty(), "a refused command line says why");
        return 0;
    }
    using Mode = explorer::ExplorerOptions::Mode;
    if (options->mode == Mode::Help)
        STICKSLIP_FUZZ_EXPECT(!options->helpText.isEmpty(), "--help has a text");
    if (options->mode == Mode::Export)
        STICKSLIP_FUZZ_EXPECT(!options->exportFile.isEmpty() && !options->view.isEmpty(),
                              "--export was accepted with a file and a view");
    STICKSLIP_FUZZ_EXPECT(options->size.width() > 0 && options->size.height() > 0,
                          "an accepted --size is positive");
    return 0;
}
