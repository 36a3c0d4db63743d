#!/usr/bin/env bash
# The sanitizer build's tests: AddressSanitizer + UndefinedBehaviorSanitizer (preset asan) over every test that
# renders nothing in-process: core, ecs, content (every importer, the rule corpus, hostile input), the CLI end
# to end (the facet processes render under the sanitizers) and the fuzz targets' kept inputs. .ci/run runs it
# after the README's test command.
set -euo pipefail
exec "$(dirname "${BASH_SOURCE[0]}")/test.sh" --preset asan -j2 "$@"
