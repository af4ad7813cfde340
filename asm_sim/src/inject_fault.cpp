/// @file inject_fault.cpp
/// rosrun asm_sim inject_fault TYPE [options] | --schedule FILE: sends fault commands to sim_node
/// over LCM (channel ASM_FAULT) and, with --wait-status, waits for each answer on
/// ASM_FAULT_STATUS. Exit 0: sent (and accepted); 1: rejected, no answer or LCM unusable;
/// 2: bad arguments or schedule file.
#include <unistd.h>
#include <chrono>
#include <iostream>
#include <thread>

#include <lcm/lcm-cpp.hpp>

#include "asm_sim/fault_schedule.h"

namespace
{
/// Collects the simulator's answers.
struct StatusWaiter
{
  int request_id = -1;
  bool answered = false;
  asm_lcm::fault_status_t status;

  void onStatus(const lcm::ReceiveBuffer*, const std::string&, const asm_lcm::fault_status_t* s)
  {
    if (s->request_id == request_id)
    {
      answered = true;
      status = *s;
    }
  }
};

double wallNow()
{
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

int64_t epochMicros()
{
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}
}  // namespace

int main(int argc, char** argv)
{
  const std::vector<std::string> args(argv + 1, argv + argc);
  asm_sim::InjectOptions options;
  std::string error;
  if (!asm_sim::parseInjectArgs(args, options, error))
  {
    std::cerr << "inject_fault: " << error << "\n" << asm_sim::injectUsage();
    return 2;
  }
  if (options.help)
  {
    std::cout << asm_sim::injectUsage();
    return 0;
  }
  lcm::LCM lcm(options.url);
  if (!lcm.good())
  {
    std::cerr << "inject_fault: --url: cannot open LCM at '" << options.url
              << "' (udpm needs a multicast route, e.g. ip route add 224.0.0.0/4 dev lo)\n";
    return 1;
  }
  StatusWaiter waiter;
  lcm.subscribe(options.channel + "_STATUS", &StatusWaiter::onStatus, &waiter);
  // Request ids unique enough between concurrent senders: pid, then the index.
  const int base = static_cast<int>(getpid() % 100000) * 1000;
  int status = 0;
  for (size_t i = 0; i < options.commands.size(); ++i)
  {
    const asm_sim::FaultCommand& c = options.commands[i];
    if (c.delay > 0)
      std::this_thread::sleep_for(std::chrono::duration<double>(c.delay));
    const int request_id = base + static_cast<int>(i);
    const asm_lcm::fault_command_t m = asm_sim::toLcm(c, request_id, epochMicros());
    waiter.request_id = request_id;
    waiter.answered = false;
    if (lcm.publish(options.channel, &m) != 0)
    {
      std::cerr << "inject_fault: publishing on " << options.channel << " failed\n";
      return 1;
    }
    std::cout << "inject_fault: sent " << m.type << " (" << m.trigger
              << (m.target.empty() ? "" : ", target " + m.target) << ") as request " << request_id
              << "\n";
    if (!options.wait_status)
      continue;
    const double end = wallNow() + options.timeout;
    while (!waiter.answered && wallNow() < end)
      lcm.handleTimeout(50);
    if (!waiter.answered)
    {
      std::cerr << "inject_fault: no answer from sim_node on " << options.channel << "_STATUS"
                << " within " << options.timeout << " s (is sim_node running on " << options.url
                << "?)\n";
      return 1;
    }
    const auto& s = waiter.status;
    if (!s.accepted)
    {
      std::cerr << "inject_fault: sim_node rejected request " << request_id << ": " << s.error
                << "\n";
      status = 1;
      continue;
    }
    std::cout << "inject_fault: accepted at step " << s.step << " (fault id " << s.fault_id
              << ", estop " << (s.estop ? "on" : "off") << ")\n";
  }
  return status;
}
