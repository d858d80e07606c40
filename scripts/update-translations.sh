#!/usr/bin/env bash
# Re-extracts every user-visible string into translations/aubs_en.ts and aubs_ja.ts (lupdate over
# the folders listed in translations/CMakeLists.txt, the update_translations target), then says
# how many Japanese entries are left to translate (type="unfinished" in aubs_ja.ts; Qt Linguist,
# `linguist translations/aubs_ja.ts`, edits them). tests/i18n fails until none is left.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if [[ ! -f build/dev/build.ninja ]]; then
  cmake --preset dev >/dev/null
fi
cmake --build build/dev --target update_translations
left="$(grep -c 'type="unfinished"' translations/aubs_ja.ts || true)"
echo "translations/aubs_ja.ts: ${left} entr(ies) left to translate"
