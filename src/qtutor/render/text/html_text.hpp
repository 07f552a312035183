#pragma once

#include <string>
#include <string_view>

namespace qtutor {

// Text for HTML element content and quoted attribute values: & < > " ' become
// the entities &amp; &lt; &gt; &quot; &#39;, so that the text shows as written
// and never opens a tag, an entity or ends an attribute. Other bytes pass
// through (the page is UTF-8).
std::string html_text(std::string_view text);

} // namespace qtutor
