// The rehearsal's live view (`icub-twin rehearse --serve HOST:PORT`): one web page and one
// WebSocket, served by CivetWeb (Debian's libcivetweb: a small embeddable HTTP and WebSocket
// server). The page shows the eye images and the free camera as JPEG frames, the robot's
// activity and the session's replies, and sends typed commands and camera moves back.
//
// Frames go out from a sender thread that keeps only the newest one, so a slow or vanished
// browser never holds up the twin. Messages from pages are queued for the twin's thread.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

struct mg_context;
struct mg_connection;

namespace icub::cli {

// A message from a page: a command line, or a move of the free camera (degrees, metres).
struct PageMessage {
  enum class Kind { command, camera } kind = Kind::command;
  std::string text;
  double azimuth = 0, elevation = 0, distance = 0;
};

// One picture of the live view: a tag ('L' left eye, 'R' right eye, 'F' free camera) and JPEG.
struct LivePicture {
  char tag = 'L';
  std::vector<unsigned char> jpeg;
};

class LiveViewServer {
 public:
  // `address`: "IPv4:PORT" (port 0 picks a free one) or a bare port (on 127.0.0.1). Throws
  // icub::Error (bad_usage) for a malformed address and icub::Error when it cannot listen.
  explicit LiveViewServer(const std::string& address);
  ~LiveViewServer();
  LiveViewServer(const LiveViewServer&) = delete;
  LiveViewServer& operator=(const LiveViewServer&) = delete;

  std::string url() const;  // http://HOST:PORT/
  int viewers() const;      // pages connected now
  // The newest frame for every page (replacing one not yet sent) and a JSON status text.
  void publish(std::vector<LivePicture> pictures, std::string status_json);
  // A JSON text for every page, in order (replies, the log).
  void broadcast(std::string json);
  std::vector<PageMessage> take_messages();

  // CivetWeb's callbacks (plain functions) reach the server through these.
  void connected(mg_connection* connection);
  void disconnected(const mg_connection* connection);
  void received(const std::string& text);

 private:
  void send_loop();

  mg_context* context_ = nullptr;
  std::string host_;
  int port_ = 0;
  std::mutex mutex_;  // the frame, the texts, the inbox
  std::condition_variable wake_;
  // Held while writing, so a page's close handler (which takes it) waits until no write is on
  // its connection; the twin's thread never takes it.
  std::mutex connections_mutex_;
  std::set<mg_connection*> connections_;
  std::atomic<int> viewers_{0};
  std::optional<std::pair<std::vector<LivePicture>, std::string>> frame_;
  std::deque<std::string> texts_;
  std::vector<PageMessage> inbox_;
  bool stopping_ = false;
  std::thread sender_;
};

}  // namespace icub::cli
