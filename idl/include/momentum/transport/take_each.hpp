#pragma once
// Takes every sample on `reader` and hands each valid one to `use` (with its SampleInfo when `use`
// takes two arguments), on loan from the reader (its
// memory, returned after each batch). Not deserialized into a sample of ours reused from take to
// take: the DDS spec leaves the data of a sample without valid_data undefined (a writer gone, as in
// a daemon's restart), and destroying such a reused sample freed a pointer that was not the heap's
// (an ASan bad free in ~PlanResult_, and munmap_chunk(): invalid pointer in Release, both during
// daemons' restarts in dds.daemon_end_to_end).
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <type_traits>

namespace momentum::transport {

template <class T, class Use>
void takeEach(eprosima::fastdds::dds::DataReader* reader, Use&& use) {
  eprosima::fastdds::dds::LoanableSequence<T> data;
  eprosima::fastdds::dds::SampleInfoSeq infos;
  while (reader->take(data, infos) == ReturnCode_t::RETCODE_OK) {
    for (eprosima::fastdds::dds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
      if (!infos[i].valid_data) continue;
      if constexpr (std::is_invocable_v<Use, const T&, const eprosima::fastdds::dds::SampleInfo&>) {
        use(static_cast<const T&>(data[i]), static_cast<const eprosima::fastdds::dds::SampleInfo&>(infos[i]));
      } else {
        use(static_cast<const T&>(data[i]));
      }
    }
    reader->return_loan(data, infos);
  }
}

}  // namespace momentum::transport
