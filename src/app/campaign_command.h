#pragma once
// `sid campaign plan | submit | status | collect | task` (docs/campaigns.md). It only starts and watches sid
// processes, so it runs without MPI: main() hands it argv before MPI_Init (an MPI process must not fork the
// MPI jobs it manages, and its children would inherit a singleton's MPI environment).
namespace sid {

int campaign_main(int argc, char** argv);

}  // namespace sid
