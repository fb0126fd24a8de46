#include "cli/rehearse/live_view_server.hpp"

#include <civetweb.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli/live_page.hpp"
#include "common/error.hpp"

namespace icub::cli {
namespace {

LiveViewServer& server_of(void* data) {
  return *static_cast<LiveViewServer*>(data);
}

int serve_page(mg_connection* connection, void* /*data*/) {
  const std::string_view page = kLivePage;
  mg_send_http_ok(connection, "text/html; charset=utf-8", static_cast<long long>(page.size()));
  mg_write(connection, page.data(), page.size());
  return 200;
}

// Only our own page may connect: a browser lets any site open a WebSocket to 127.0.0.1, and a
// command such as `save FILE` writes files. The page's origin is the address it was loaded from,
// which is the Host it sends (also through an SSH tunnel).
int accept_socket(const mg_connection* connection, void* /*data*/) {
  const char* origin = mg_get_header(connection, "Origin");
  const char* host = mg_get_header(connection, "Host");
  if (origin == nullptr) return 0;  // not a browser (0: accept)
  return host != nullptr && std::string(origin) == "http://" + std::string(host) ? 0 : 1;
}

void socket_ready(mg_connection* connection, void* data) {
  server_of(data).connected(connection);
}

int socket_data(mg_connection* /*connection*/, int flags, char* bytes, size_t length, void* data) {
  const int opcode = flags & 0xf;
  if (opcode == MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE) return 0;
  // Page messages are small JSON texts; anything longer is not from our page.
  if (opcode == MG_WEBSOCKET_OPCODE_TEXT && length <= 4096)
    server_of(data).received(std::string(bytes, length));
  return 1;
}

void socket_closed(const mg_connection* connection, void* data) {
  server_of(data).disconnected(connection);
}

// "127.0.0.1:8080" or "8080" (loopback): the host must be an IPv4 address, so the server
// binds exactly where it is told.
std::pair<std::string, int> parse_address(const std::string& address) {
  static const std::regex with_host(R"(^(\d{1,3}(?:\.\d{1,3}){3}):(\d{1,5})$)");
  static const std::regex port_only(R"(^(\d{1,5})$)");
  std::smatch match;
  std::string host = "127.0.0.1", port;
  if (std::regex_match(address, match, with_host)) {
    host = match[1];
    port = match[2];
  } else if (std::regex_match(address, match, port_only)) {
    port = match[1];
  } else {
    throw usage_error("'" + address + "' is not IPv4:PORT or PORT (e.g. 127.0.0.1:8080)", "serve");
  }
  const int number = std::stoi(port);
  if (number > 65535) throw usage_error("port " + port + " is above 65535", "serve");
  return {host, number};
}

}  // namespace

LiveViewServer::LiveViewServer(const std::string& address) {
  const auto [host, port] = parse_address(address);
  host_ = host;
  mg_init_library(MG_FEATURES_WEBSOCKET);
  if (mg_check_feature(MG_FEATURES_WEBSOCKET) == 0)
    throw Error("this CivetWeb library has no WebSocket support");
  const std::string ports = host + ":" + std::to_string(port);
  const char* options[] = {"listening_ports",      ports.c_str(), "num_threads", "4",
                           "websocket_timeout_ms", "3600000",     nullptr};
  mg_callbacks callbacks{};
  context_ = mg_start(&callbacks, this, options);
  if (context_ == nullptr) {
    mg_exit_library();
    throw Error("cannot listen on " + ports + " (in use, or not an address of this machine)")
        .field("serve");
  }
  mg_server_port bound[4];
  const int count = mg_get_server_ports(context_, 4, bound);
  port_ = count > 0 ? bound[0].port : port;
  mg_set_request_handler(context_, "/$", serve_page, this);
  mg_set_websocket_handler(context_, "/live", accept_socket, socket_ready, socket_data,
                           socket_closed, this);
  sender_ = std::thread([this] { send_loop(); });
}

LiveViewServer::~LiveViewServer() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  sender_.join();
  mg_stop(context_);
  mg_exit_library();
}

std::string LiveViewServer::url() const {
  return "http://" + host_ + ":" + std::to_string(port_) + "/";
}

int LiveViewServer::viewers() const {
  return viewers_.load();
}

void LiveViewServer::publish(std::vector<LivePicture> pictures, std::string status_json) {
  {
    const std::lock_guard lock(mutex_);
    frame_.emplace(std::move(pictures), std::move(status_json));
  }
  wake_.notify_all();
}

void LiveViewServer::broadcast(std::string json) {
  {
    const std::lock_guard lock(mutex_);
    if (texts_.size() >= 1000) texts_.pop_front();  // nobody is reading: keep the newest
    texts_.push_back(std::move(json));
  }
  wake_.notify_all();
}

std::vector<PageMessage> LiveViewServer::take_messages() {
  const std::lock_guard lock(mutex_);
  return std::exchange(inbox_, {});
}

void LiveViewServer::connected(mg_connection* connection) {
  const std::lock_guard lock(connections_mutex_);
  connections_.insert(connection);
  viewers_ = static_cast<int>(connections_.size());
}

void LiveViewServer::disconnected(const mg_connection* connection) {
  const std::lock_guard lock(connections_mutex_);
  connections_.erase(const_cast<mg_connection*>(connection));
  viewers_ = static_cast<int>(connections_.size());
}

void LiveViewServer::received(const std::string& text) {
  // Whatever a page sends, nothing here may throw: this runs on CivetWeb's thread.
  const nlohmann::json message = nlohmann::json::parse(text, nullptr, false);
  if (!message.is_object() || !message.contains("type") || !message["type"].is_string()) return;
  PageMessage parsed;
  const std::string type = message["type"].get<std::string>();
  if (type == "command" && message.contains("text") && message["text"].is_string()) {
    parsed.text = message["text"].get<std::string>().substr(0, 1000);
  } else if (type == "camera") {
    parsed.kind = PageMessage::Kind::camera;
    const std::pair<const char*, double*> fields[] = {{"azimuth", &parsed.azimuth},
                                                      {"elevation", &parsed.elevation},
                                                      {"distance", &parsed.distance}};
    for (const auto& [key, value] : fields) {
      if (!message.contains(key) || !message[key].is_number()) return;
      *value = message[key].get<double>();
      if (!std::isfinite(*value)) return;
    }
  } else {
    return;
  }
  const std::lock_guard lock(mutex_);
  if (inbox_.size() < 100) inbox_.push_back(std::move(parsed));
}

void LiveViewServer::send_loop() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stopping_ || frame_ || !texts_.empty(); });
    if (stopping_) return;
    std::deque<std::string> texts = std::exchange(texts_, {});
    auto frame = std::exchange(frame_, std::nullopt);
    lock.unlock();
    {
      const std::lock_guard writing(connections_mutex_);
      for (mg_connection* connection : connections_) {
        for (const std::string& text : texts)
          mg_websocket_write(connection, MG_WEBSOCKET_OPCODE_TEXT, text.data(), text.size());
        if (!frame) continue;
        for (const LivePicture& picture : frame->first) {
          std::vector<char> message(1 + picture.jpeg.size());
          message[0] = picture.tag;
          std::copy(picture.jpeg.begin(), picture.jpeg.end(), message.begin() + 1);
          mg_websocket_write(connection, MG_WEBSOCKET_OPCODE_BINARY, message.data(),
                             message.size());
        }
        mg_websocket_write(connection, MG_WEBSOCKET_OPCODE_TEXT, frame->second.data(),
                           frame->second.size());
      }
    }
    lock.lock();
  }
}

}  // namespace icub::cli
